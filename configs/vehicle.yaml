# yaml-language-server: $schema=../schemas/vehicle.schema.json
# Vehicle parameters of the tilting-rotor quadcopter. The paper (Nemati & Kumar) gives no numbers;
# these are the widely used values of a small quadrotor identified by T. Bresciani, "Modelling,
# Identification and Control of a Quadrotor Helicopter", MSc thesis, Lund University, 2008, as
# tabulated in T. Luukkonen, "Modelling and control of quadcopter", Aalto University, 2011, Table 1.
# The tilting servos are taken as massless and ideal (as in the paper).
mass: 0.468                               # kg, m (Luukkonen Table 1)
gravity: 9.81                             # m/s^2, g
arm_length: 0.225                         # m, l, centre of mass to rotor hub (Luukkonen Table 1)
inertia: [4.856e-3, 4.856e-3, 8.801e-3]   # kg m^2, Ix Iy Iz (Luukkonen Table 1)
thrust_coefficient: 2.98e-6               # N/(rad/s)^2, Kf (Luukkonen Table 1, k)
torque_coefficient: 1.14e-7               # N m/(rad/s)^2, Km (Luukkonen Table 1, b)
linear_drag: [0.0, 0.0, 0.0]              # N/(m/s), C1 C2 C3; "negligible at low speed" (paper, Sec. II-A)
angular_drag: [0.0, 0.0, 0.0]             # N m/(rad/s), C1' C2' C3'
