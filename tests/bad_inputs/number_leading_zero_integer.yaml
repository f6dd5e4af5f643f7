# A whole number with a leading zero: YAML 1.1 reads 010 as octal 8, YAML 1.2 as 10; refused.
# expect: number_leading_zero_integer.yaml:5:17: output.every: '010': a leading zero is not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 010}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
