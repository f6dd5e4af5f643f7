# A full-pose gain that is not positive.
# expect: full_pose_gain_zero.yaml:9:16: gains.kd_attitude: element 2 must be > 0 (got 0)
vehicle: configs/vehicle.yaml
controller: {law: full_pose}
gains:
  kp_position: [16, 16, 16]
  kd_position: [8, 8, 8]
  kp_attitude: [1600, 1600, 1600]
  kd_attitude: [80, 80, 0]
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
