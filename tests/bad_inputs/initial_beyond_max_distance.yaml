# An initial position 20 km from the origin, beyond the default distance limit (10 km).
# expect: initial_beyond_max_distance.yaml:6:3: initial: the initial state is outside sim.abort: distance = 20000 exceeds sim.abort.max_distance = 10000
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
initial:
  position: [0, 20000, 0]
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
