# yaml-language-server: $schema=../schemas/scenario.schema.json
# Full-pose control (docs/control.md, section 2): take off to 1 m, then hold that position while
# the attitude turns to roll 30 deg, pitch 30 deg, held to the end. Outside the paired-tilt envelope
# (docs/trim.md: 19.47 deg of pure roll or pitch), reachable with four independent tilts.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains_full_pose.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 10.0, integrator: euler}
output: {every: 1}
initial:
  position: [0.0, 0.0, 0.0]      # m
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.0, 0.0, 0.0]}
    - {t: 3.0, position: [0.0, 0.0, 1.0]}     # vertical take-off, then held
  attitude:                      # the attitude to hold, linear between entries
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 3.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 6.0, roll_deg: 30.0, pitch_deg: 30.0, yaw_deg: 0.0}
