# An infinite impact-speed limit (.inf is not a number tiltsim accepts; a large one switches it off).
# expect: abort_max_impact_speed_inf.yaml:4:59: sim.abort.max_impact_speed: must be a finite number
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, abort: {max_impact_speed: .inf}}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
