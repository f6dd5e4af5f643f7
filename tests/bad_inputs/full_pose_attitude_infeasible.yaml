# law full_pose: an attitude the vehicle cannot hold at rest within its +-45 deg tilt limits
# (pure pitch can be held up to about 37.8 deg with them).
# expect: full_pose_attitude_infeasible.yaml:14:7: reference.attitude[1]: the vehicle cannot hold roll 0 deg, pitch 50 deg at rest
# expect: tilt limits [-45, 45] deg (law full_pose)
vehicle: configs/vehicle_actuated.yaml
gains: configs/gains_full_pose.yaml
controller: {law: full_pose}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
  attitude:
    - {t: 0.0, pitch_deg: 30}
    - {t: 1.0, pitch_deg: 50}
