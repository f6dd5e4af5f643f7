# yaml-language-server: $schema=../schemas/scenario.schema.json
# The paper's mission (scenarios/fullpose_paper_pitch18.yaml: same waypoints, same 0 -> 18 deg
# pitch schedule) flown by the full-pose controller (docs/control.md, section 2) on the vehicle with
# real actuators: motor and servo lags, +-45 deg tilt range, slew limit, rotor-speed limits, rotor
# inertia. The attitude loop is slower (configs/gains_full_pose_actuated.yaml: the servo lag).
# Forward Euler.
vehicle: ../configs/vehicle_actuated.yaml
gains: ../configs/gains_full_pose_actuated.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 12.0, integrator: euler}
output: {every: 1}
initial:
  position: [0.1, 0.05, 0.0]     # m
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.1, 0.05, 0.0]}
    - {t: 3.0, position: [0.1, 0.05, 1.0]}    # vertical take-off
    - {t: 4.0, position: [0.1, 0.05, 1.0]}
    - {t: 9.0, position: [6.5, 0.3, 1.0]}     # horizontal flight to the destination
  attitude:                      # the attitude to hold, linear between entries
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 1.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 4.0, roll_deg: 0.0, pitch_deg: 18.0, yaw_deg: 0.0}
