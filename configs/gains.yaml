# yaml-language-server: $schema=../schemas/gains.schema.json
# Gains of the paper's PD controller (Sec. III), named after its symbols. Attitude gains turn an
# angle error into a rotor-speed deviation; see docs/model.md, "Choosing the gains", for the
# closed-loop frequencies they give with configs/vehicle.yaml.
# Eq. (23), position PD per world axis
kp_x: 6.0          # 1/s^2, k_{p,1}
kd_x: 4.4          # 1/s,   k_{d,1}
kp_y: 6.0          # 1/s^2, k_{p,2}
kd_y: 4.4          # 1/s,   k_{d,2}
kp_z: 8.0          # 1/s^2, k_{p,3}
kd_z: 5.0          # 1/s,   k_{d,3}
# Eq. (20), attitude PD: rotor-speed deviation per attitude error
kp_phi: 2000.0     # (rad/s)/rad,     k_{p,phi}
kd_phi: 120.0       # (rad/s)/(rad/s), k_{d,phi}
kp_theta: 2000.0   # (rad/s)/rad,     k_{p,theta}
kd_theta: 120.0     # (rad/s)/(rad/s), k_{d,theta}
kp_psi: 3000.0     # (rad/s)/rad,     k_{p,psi}
kd_psi: 350.0      # (rad/s)/(rad/s), k_{d,psi}
# Eq. (22), tilt deviation PD
kp_phi_h: 0.5      # rad/rad,     k_{p,phi_h}
kd_phi_h: 0.05     # rad/(rad/s), k_{d,phi_h}
kp_theta_h: 0.5    # rad/rad,     k_{p,theta_h}
kd_theta_h: 0.05   # rad/(rad/s), k_{d,theta_h}
# Bound on the attitude correction of Eq. (24)-(25), not in the paper
max_attitude_correction_deg: 25.0   # deg
