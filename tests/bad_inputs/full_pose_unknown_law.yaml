# An unknown controller.law.
# expect: full_pose_unknown_law.yaml:5:19: controller.law: unknown control law 'fullpose'
vehicle: configs/vehicle.yaml
gains: configs/gains_full_pose.yaml
controller: {law: fullpose}
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0, 0, 1]}
