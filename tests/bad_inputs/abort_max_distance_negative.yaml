# A negative distance limit.
# expect: abort_max_distance_negative.yaml:4:55: sim.abort.max_distance: must be > 0 (got -5)
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, abort: {max_distance: -5}}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
