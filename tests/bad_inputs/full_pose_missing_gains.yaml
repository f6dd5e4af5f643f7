# law full_pose without gains.
# expect: full_pose_missing_gains.yaml:3:1: gains: missing required key
vehicle: configs/vehicle.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
