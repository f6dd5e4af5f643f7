# A turbulence scale length of zero.
# expect: environment.wind.turbulence.length_scale: element 2 must be > 0 (got 0)
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
environment:
  wind:
    turbulence: {model: dryden, sigma: [1.0, 1.0, 0.5], length_scale: [20, 20, 0]}
