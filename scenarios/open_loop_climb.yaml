# yaml-language-server: $schema=../schemas/scenario.schema.json
# Open loop: rotor speeds and tilts are scheduled, no controller. Equal speeds above the level-hover
# speed w_h = sqrt(m g / (4 Kf)) = 620.61 rad/s (Eq. (7)) climb, equal to it coast, below it sink;
# with no tilt and equal speeds the attitude stays level. Each entry holds until the next.
vehicle: ../configs/vehicle.yaml
sim: {dt: 0.001, duration: 4.0, integrator: rk4}
output: {every: 10}
initial:
  position: [0.0, 0.0, 1.0]      # m
open_loop:
  - {t: 0.0, rotor_speeds: [650, 650, 650, 650], tilt_deg: [0, 0, 0, 0]}
  - {t: 1.0, rotor_speeds: [620.61, 620.61, 620.61, 620.61], tilt_deg: [0, 0, 0, 0]}
  - {t: 2.0, rotor_speeds: [590, 590, 590, 590], tilt_deg: [0, 0, 0, 0]}
