# A gust with a negative duration.
# expect: environment.wind.gusts[1].duration: must be > 0 (got -1)
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
environment:
  wind:
    gusts:
      - {t: 0.2, duration: 0.5, amplitude: [1, 0, 0]}
      - {t: 0.5, duration: -1, amplitude: [1, 0, 0]}
