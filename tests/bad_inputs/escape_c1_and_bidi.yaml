# C1 controls (U+009B is CSI on some terminals) and a right-to-left override (U+202E) in a value.
# expect: escape_c1_and_bidi.yaml:5:45: sim.integrator: unknown integrator '\u009b2J\u202eeuler'
# command: validate
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, integrator: "\x9b2J\u202Eeuler"}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
