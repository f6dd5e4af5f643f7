# A YAML 1.2 octal whole number (0o10): refused, decimal only.
# expect: number_octal_prefix.yaml:5:17: output.every: '0o10': octal and binary numbers are not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 0o10}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
