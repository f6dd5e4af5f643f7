# A key that is a YAML escape of a terminal sequence: named escaped.
# expect: escape_in_key.yaml:6:1: \x1b[31mred\n: unknown key
# command: validate
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
"\e[31mred\n": 1
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
