# One entry naming both a rotor and a servo.
# expect: fault_rotor_and_servo.yaml:10:10: faults[0]: a fault names exactly one of 'rotor' and 'servo'
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: 1, rotor: 1, servo: 1, effectiveness: 0.5}]
