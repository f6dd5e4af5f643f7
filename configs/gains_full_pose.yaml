# yaml-language-server: $schema=../schemas/gains_full_pose.schema.json
# Gains of the full-pose controller (controller: {law: full_pose}; docs/control.md, section 2).
# Each axis is a critically damped second-order loop: kp = wn^2, kd = 2 wn.
# (C10), position PD per world axis x, y, z: wn = 4 rad/s
kp_position: [16.0, 16.0, 16.0]      # 1/s^2
kd_position: [8.0, 8.0, 8.0]         # 1/s
# (C13), attitude PD on SO(3) per body axis, normalised by the inertia J: wn = 40 rad/s
kp_attitude: [1600.0, 1600.0, 1600.0]  # 1/s^2 (times J: N m/rad)
kd_attitude: [80.0, 80.0, 80.0]        # 1/s   (times J: N m/(rad/s))
