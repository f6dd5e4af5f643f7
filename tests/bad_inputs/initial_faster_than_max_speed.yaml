# An initial velocity beyond the default speed limit (100 m/s).
# expect: initial_faster_than_max_speed.yaml:6:3: initial: the initial state is outside sim.abort: speed = 300 exceeds sim.abort.max_speed = 100
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
initial:
  position: [0, 0, 1]
  velocity: [0, 0, 300]
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
