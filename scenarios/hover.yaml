# yaml-language-server: $schema=../schemas/scenario.schema.json
# Level hover at 1 m (Sec. II-A, Eq. (6)-(7)): the controller holds position and a level attitude.
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains.yaml
controller: {hover: theorem}
sim: {dt: 0.001, duration: 5.0, integrator: euler}
output: {every: 10}
initial:
  position: [0.0, 0.0, 1.0]      # m
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
  attitude:
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
