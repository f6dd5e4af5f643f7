# A zero speed limit: no state could satisfy it.
# expect: abort_max_speed_zero.yaml:4:52: sim.abort.max_speed: must be > 0 (got 0)
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, abort: {max_speed: 0}}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
