# A fault at t = -1 s.
# expect: fault_negative_time.yaml:10:14: faults[0].t: must be >= 0 (got -1)
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: -1, rotor: 1, effectiveness: 0.5}]
