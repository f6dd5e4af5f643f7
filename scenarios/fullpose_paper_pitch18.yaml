# yaml-language-server: $schema=../schemas/scenario.schema.json
# The paper's mission (scenarios/paper_pitch18.yaml: same waypoints, same 0 -> 18 deg pitch
# schedule) flown by the full-pose controller (docs/control.md, section 2): the attitude schedule is
# the attitude to hold while the vehicle translates. Start at (0.1, 0.05, 0), vertical take-off to
# 1 m, then horizontal flight to (6.5, 0.3, 1). Pitch 0 deg until t = 1 s, ramping linearly to 18
# deg at t = 4 s and held; roll 0. Forward Euler, as in the paper.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains_full_pose.yaml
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
