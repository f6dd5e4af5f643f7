# A printable-ASCII file whose double-quoted string holds an escape sequence (\e[2J clears the
# screen): the message shows it escaped, no ESC byte reaches the terminal (run_case.sh checks).
# expect: escape_in_string_value.yaml:6:45: sim.integrator: unknown integrator '\x1b[2J' (expected: euler, rk4)
# command: validate
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0, integrator: "\e[2J"}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
