# yaml-language-server: $schema=../schemas/scenario.schema.json
# Full-pose hover at 1 m (docs/control.md, section 2) losing rotor 1 (the front rotor, +x) completely
# at t = 3 s; with controller.fault_aware the allocation drops its columns from then on and
# re-allocates on the three rotors left (docs/faults.md).
vehicle: ../configs/vehicle.yaml
gains: ../configs/gains_full_pose.yaml
controller: {law: full_pose, fault_aware: true}
sim: {dt: 0.001, duration: 8.0, integrator: euler}
output: {every: 1}
faults:
  - {t: 3.0, rotor: 1, effectiveness: 0.0}
initial:
  position: [0.0, 0.0, 1.0]      # m
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
  attitude:
    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}
