# A rotor effectiveness of 1.2.
# expect: fault_effectiveness_above_one.yaml:10:42: faults[0].effectiveness: must lie in [0, 1] (got 1.2)
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: 1, rotor: 1, effectiveness: 1.2}]
