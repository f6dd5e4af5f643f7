# yaml-language-server: $schema=../schemas/scenario.schema.json
# Full-pose control (docs/control.md, section 2): take off to 1 m, then fly 4 m along x and 2 m
# along y (4.47 m horizontally) with roll = pitch = 0 throughout: the motion is made by tilting
# the rotors alone, the body stays level.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains_full_pose.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 12.0, integrator: euler}
output: {every: 1}
initial:
  position: [0.0, 0.0, 0.0]      # m
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.0, 0.0, 0.0]}
    - {t: 3.0, position: [0.0, 0.0, 1.0]}     # vertical take-off
    - {t: 4.0, position: [0.0, 0.0, 1.0]}
    - {t: 9.0, position: [4.0, 2.0, 1.0]}     # level horizontal flight
  attitude:                      # the attitude to hold: level
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
