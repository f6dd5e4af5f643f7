# A seed that is not a whole number.
# expect: seed_not_whole.yaml:7:7: seed: expected a whole number
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
seed: 1.5
