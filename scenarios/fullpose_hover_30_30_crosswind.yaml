# yaml-language-server: $schema=../schemas/scenario.schema.json
# scenarios/fullpose_hover_30_30.yaml (take off to 1 m, then hold that position at roll 30 deg,
# pitch 30 deg) in a steady 5 m/s crosswind from -y (docs/model.md, "Wind and turbulence"). The
# wind acts through the drag on the air-relative velocity, Eq. (W2): the vehicle is
# configs/vehicle.yaml with Luukkonen's Table 1 drag, A_x = A_y = A_z = 0.25 kg/s (configs/vehicle.yaml
# has none), so the crosswind pushes with 0.25 * 5 = 1.25 N, about 27 % of the weight. The
# position loop is a PD (docs/control.md (C10)) without integral action: the push leaves a steady
# offset downwind of F / (m kp_y) = 1.25 / (0.468 * 16) = 0.167 m, while the attitude is held.
vehicle:
  mass: 0.468                               # kg
  gravity: 9.81                             # m/s^2
  arm_length: 0.225                         # m
  inertia: [4.856e-3, 4.856e-3, 8.801e-3]   # kg m^2
  thrust_coefficient: 2.98e-6               # N/(rad/s)^2
  torque_coefficient: 1.14e-7               # N m/(rad/s)^2
  linear_drag: [0.25, 0.25, 0.25]           # N/(m/s), Luukkonen Table 1 (A_x, A_y, A_z)
  angular_drag: [0.0, 0.0, 0.0]             # N m/(rad/s)
gains: ../configs/gains_full_pose.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 10.0, integrator: euler}
output: {every: 1}
initial:
  position: [0.0, 0.0, 0.0]      # m
environment:
  wind:
    mean: [0.0, 5.0, 0.0]        # m/s, from -y towards +y
reference:
  waypoints:                     # minimum-jerk between waypoints, held after the last
    - {t: 0.0, position: [0.0, 0.0, 0.0]}
    - {t: 3.0, position: [0.0, 0.0, 1.0]}     # vertical take-off, then held
  attitude:                      # the attitude to hold, linear between entries
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 3.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
    - {t: 6.0, roll_deg: 30.0, pitch_deg: 30.0, yaw_deg: 0.0}
