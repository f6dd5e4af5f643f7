# controller.hover is the paper law's operating point: an error with law full_pose.
# expect: full_pose_with_hover.yaml:5:37: controller.hover: applies to law paper only
vehicle: configs/vehicle.yaml
gains: configs/gains_full_pose.yaml
controller: {law: full_pose, hover: trim}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
