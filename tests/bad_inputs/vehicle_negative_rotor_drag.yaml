# A negative rotor drag coefficient.
# expect: vehicle.rotor_drag_coefficient: must be >= 0 (got -0.0001)
vehicle:
  mass: 0.468
  gravity: 9.81
  arm_length: 0.225
  inertia: [4.856e-3, 4.856e-3, 8.801e-3]
  thrust_coefficient: 2.98e-6
  torque_coefficient: 1.14e-7
  rotor_drag_coefficient: -1e-4
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
