# yaml-language-server: $schema=../schemas/scenario.schema.json
# Full-pose control (docs/control.md, section 2): take off to 1 m and hold that position while the
# pitch swings between +30 deg and -30 deg (linear segments of 2 s), then returns to level.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains_full_pose.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 16.0, integrator: euler}
output: {every: 1}
initial:
  position: [0.0, 0.0, 0.0]      # m
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.0, 0.0, 0.0]}
    - {t: 3.0, position: [0.0, 0.0, 1.0]}     # vertical take-off, then held
  attitude:                      # the attitude to hold, linear between entries
    - {t: 0.0, pitch_deg: 0.0}
    - {t: 3.0, pitch_deg: 0.0}
    - {t: 5.0, pitch_deg: 30.0}
    - {t: 7.0, pitch_deg: 30.0}
    - {t: 9.0, pitch_deg: -30.0}
    - {t: 11.0, pitch_deg: -30.0}
    - {t: 13.0, pitch_deg: 30.0}
    - {t: 15.0, pitch_deg: 0.0}
