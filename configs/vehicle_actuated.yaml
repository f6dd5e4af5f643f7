# yaml-language-server: $schema=../schemas/vehicle.schema.json
# configs/vehicle.yaml's quadrotor (Luukkonen 2011, Table 1) with real actuators: rotor-speed and
# tilt limits, motor and servo lags, a servo slew-rate limit and the rotors' inertia
# (docs/model.md, "Actuators" and "Gyroscopic terms").
mass: 0.468                               # kg, m (Luukkonen Table 1)
gravity: 9.81                             # m/s^2, g
arm_length: 0.225                         # m, l (Luukkonen Table 1)
inertia: [4.856e-3, 4.856e-3, 8.801e-3]   # kg m^2, Ix Iy Iz (Luukkonen Table 1)
thrust_coefficient: 2.98e-6               # N/(rad/s)^2, Kf (Luukkonen Table 1, k)
torque_coefficient: 1.14e-7               # N m/(rad/s)^2, Km (Luukkonen Table 1, b)
linear_drag: [0.0, 0.0, 0.0]              # N/(m/s), C1 C2 C3
angular_drag: [0.0, 0.0, 0.0]             # N m/(rad/s), C1' C2' C3'
# Actuators. Luukkonen gives the rotor inertia only; the limits, lags and slew rate are the
# illustrative values of the model-fidelity issue (a small brushless motor and hobby servo).
rotor_speed_limits: [0.0, 1200.0]         # rad/s, commands clamped into this range
motor_time_constant: 0.02                 # s, first-order lag command -> rotor speed
tilt_limits_deg: [-45.0, 45.0]            # deg, each tilt command clamped into this range
tilt_rate_limit_deg_s: 300.0              # deg/s, servo slew-rate limit
servo_time_constant: 0.03                 # s, first-order lag command -> tilt
rotor_inertia: 3.357e-5                   # kg m^2, Jr about the spin axis (Luukkonen Table 1, I_M)
