# yaml-language-server: $schema=../schemas/scenario.schema.json
# The paper's mission (paper_pitch18.yaml) with rotor 1 (the front rotor, +x) making only 70 % of
# its thrust and torque from t = 6 s, in the middle of the horizontal flight (docs/faults.md). The
# paper's controller does not know of the fault.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains.yaml
controller: {hover: theorem}
sim: {dt: 0.001, duration: 12.0, integrator: euler}
output: {every: 1}
faults:
  - {t: 6.0, rotor: 1, effectiveness: 0.7}
initial:
  position: [0.1, 0.05, 0.0]     # m
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.1, 0.05, 0.0]}
    - {t: 3.0, position: [0.1, 0.05, 1.0]}    # vertical take-off
    - {t: 4.0, position: [0.1, 0.05, 1.0]}
    - {t: 9.0, position: [6.5, 0.3, 1.0]}     # horizontal flight to the destination
  attitude:                      # hover-attitude reference, linear between entries
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 1.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 4.0, roll_deg: 0.0, pitch_deg: 18.0, yaw_deg: 0.0}
