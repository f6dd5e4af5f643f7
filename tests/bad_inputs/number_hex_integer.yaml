# A hexadecimal whole number (YAML 1.1 and yaml-cpp read 0x10 as 16): refused, decimal only.
# expect: number_hex_integer.yaml:5:17: output.every: '0x10': hexadecimal numbers are not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 0x10}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
