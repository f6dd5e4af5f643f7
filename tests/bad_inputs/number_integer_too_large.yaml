# A whole number beyond the range of a long.
# expect: number_integer_too_large.yaml:5:17: output.every: '99999999999999999999': out of range
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 99999999999999999999}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
