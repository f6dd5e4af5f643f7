# law full_pose with the paper law's gains file: the gains are read with the full-pose table.
# expect: configs/gains.yaml:6:1: gains.kp_position: missing required key
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
