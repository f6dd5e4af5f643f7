# yaml-language-server: $schema=../schemas/gains_full_pose.schema.json
# Gains of the full-pose controller for configs/vehicle_actuated.yaml (docs/control.md, section 2).
# configs/gains_full_pose.yaml with a slower attitude loop: its 40 rad/s lies beyond the corner of
# the 30 ms servo lag (1/0.03 = 33 rad/s), which the controller does not model; with it the
# errors grow until the allocation saturates against the +-45 deg tilt limits and the paper
# mission is lost. At 15 rad/s (critically damped) the mission flies without saturation.
# (C10), position PD per world axis x, y, z: wn = 4 rad/s
kp_position: [16.0, 16.0, 16.0]      # 1/s^2
kd_position: [8.0, 8.0, 8.0]         # 1/s
# (C13), attitude PD on SO(3) per body axis, normalised by the inertia J: wn = 15 rad/s
kp_attitude: [225.0, 225.0, 225.0]   # 1/s^2 (times J: N m/rad)
kd_attitude: [30.0, 30.0, 30.0]      # 1/s   (times J: N m/(rad/s))
