# A servo fault with stuck: false.
# expect: fault_servo_not_stuck.yaml:10:34: faults[0].stuck: must be true
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
faults: [{t: 1, servo: 2, stuck: false}]
