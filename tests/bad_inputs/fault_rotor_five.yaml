# A fault on rotor 5 (rotors are numbered 1-4).
# expect: fault_rotor_five.yaml:10:24: faults[0].rotor: must lie in [1, 4] (got 5)
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: 1, rotor: 5, effectiveness: 0.5}]
