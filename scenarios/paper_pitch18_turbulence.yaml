# yaml-language-server: $schema=../schemas/scenario.schema.json
# The paper mission (scenarios/paper_pitch18.yaml: take-off to 1 m, pitch reference ramped to 18 deg,
# flight to (6.5, 0.3, 1)) in a 3 m/s crosswind from -y with MIL-F-8785C moderate Dryden turbulence
# (W20 = 30 kt = 15.4 m/s, low-altitude model at its 10 ft floor: sigma_u = sigma_v = 3.03 m/s,
# sigma_w = 1.54 m/s, L_u = L_v = 23.05 m, L_w = 3.05 m; docs/model.md Eq. (W10)-(W11)) and one
# 1 - cos gust of 3 m/s along +x peaking at t = 7 s (Eq. (W3)). The wind acts through the drag on
# the air-relative velocity (Eq. (W2)): the vehicle is configs/vehicle.yaml with Luukkonen's
# Table 1 drag, A_x = A_y = A_z = 0.25 kg/s (configs/vehicle.yaml has none).
vehicle:
  mass: 0.468                               # kg
  gravity: 9.81                             # m/s^2
  arm_length: 0.225                         # m
  inertia: [4.856e-3, 4.856e-3, 8.801e-3]   # kg m^2
  thrust_coefficient: 2.98e-6               # N/(rad/s)^2
  torque_coefficient: 1.14e-7               # N m/(rad/s)^2
  linear_drag: [0.25, 0.25, 0.25]           # N/(m/s), Luukkonen Table 1 (A_x, A_y, A_z)
  angular_drag: [0.0, 0.0, 0.0]             # N m/(rad/s)
gains: ../configs/gains.yaml
controller: {hover: theorem}
sim: {dt: 0.001, duration: 12.0, integrator: euler}
output: {every: 1}
seed: 1
initial:
  position: [0.1, 0.05, 0.0]     # m
environment:
  wind:
    mean: [0.0, 3.0, 0.0]        # m/s, from -y towards +y
    gusts:
      - {t: 6.0, duration: 2.0, amplitude: [3.0, 0.0, 0.0]}   # s, s, m/s: peak at t = 7 s
    turbulence: {model: dryden, w20: 15.4}                    # m/s (30 kt, moderate); V = |mean|
reference:
  waypoints:
    - {t: 0.0, position: [0.1, 0.05, 0.0]}
    - {t: 3.0, position: [0.1, 0.05, 1.0]}
    - {t: 4.0, position: [0.1, 0.05, 1.0]}
    - {t: 9.0, position: [6.5, 0.3, 1.0]}
  attitude:
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 1.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 4.0, roll_deg: 0.0, pitch_deg: 18.0, yaw_deg: 0.0}
