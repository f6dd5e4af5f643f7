# --seed below zero.
# expect: --seed -1: seed: must be >= 0 (got -1)
# args: --seed -1
# position: none
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
