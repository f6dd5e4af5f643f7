# A sim.abort key without its unit.
# expect: unknown_abort_key.yaml:4:41: sim.abort.max_tilt: unknown key (did you mean 'max_tilt_deg'? expected one of: max_tilt_deg, max_rate, min_altitude, max_speed, max_distance, max_impact_speed)
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, abort: {max_tilt: 60}}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
