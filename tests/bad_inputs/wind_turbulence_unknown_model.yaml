# An unknown turbulence model name.
# expect: wind_turbulence_unknown_model.yaml:9:25: environment.wind.turbulence.model: unknown turbulence model 'karman'
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
environment:
  wind:
    turbulence: {model: karman, w20: 7.7}
