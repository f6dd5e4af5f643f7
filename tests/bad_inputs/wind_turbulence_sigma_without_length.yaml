# sigma given without length_scale.
# expect: environment.wind.turbulence: missing required key: 'length_scale'
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
environment:
  wind:
    turbulence: {model: dryden, sigma: [1, 1, 1]}
