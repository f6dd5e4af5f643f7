# yaml-language-server: $schema=../schemas/scenario.schema.json
# Theorem 1's case: hovering in place at a roll of 10 deg with the pair 1-3 tilted in parallel by
# theta_1 = 2 phi = 20 deg (theta_3 = -theta_1). The roll reference ramps from 0 to 10 deg between
# t = 1 s and t = 3 s; the position reference stays at (0, 0, 1).
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains.yaml
controller: {hover: theorem}
sim: {dt: 0.001, duration: 8.0, integrator: euler}
output: {every: 10}
initial:
  position: [0.0, 0.0, 1.0]      # m
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
  attitude:
    - {t: 0.0, roll_deg: 0.0}
    - {t: 1.0, roll_deg: 0.0}
    - {t: 3.0, roll_deg: 10.0}
