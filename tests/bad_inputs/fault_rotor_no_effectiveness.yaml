# A rotor fault without its effectiveness.
# expect: fault_rotor_no_effectiveness.yaml:10:10: faults[0]: a rotor fault needs 'effectiveness'
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: 1, rotor: 2}]
