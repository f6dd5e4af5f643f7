# yaml-language-server: $schema=../schemas/scenario.schema.json
# The paper's mission (paper_pitch18.yaml) with a motion-capture-grade feedback (docs/faults.md):
# the controller runs at 200 Hz (every 5th step of 1 ms, its command held in between), sees the
# state 5 ms late, with 1 mm of position noise, 1 cm/s of velocity noise, 0.1 deg of attitude
# noise, 0.01 rad/s of body-rate noise and a gyro bias drifting by 0.001 rad/s per sqrt(s).
# Noise from the scenario's seed (change it with --seed N).
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains.yaml
controller: {hover: theorem}
sim: {dt: 0.001, duration: 12.0, integrator: euler}
seed: 1
output: {every: 1, measured: true}
feedback:
  rate_hz: 200                   # Hz: every 5 steps
  delay_s: 0.005                 # s: 5 steps
  noise:
    position_m: 0.001
    velocity_m_s: 0.01
    attitude_deg: 0.1
    rate_rad_s: 0.01
    gyro_bias_rate_rad_s_sqrt_s: 0.001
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
