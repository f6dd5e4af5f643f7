# A mean wind with two components.
# expect: environment.wind.mean: expected 3 numbers
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
environment:
  wind: {mean: [3, 0]}
