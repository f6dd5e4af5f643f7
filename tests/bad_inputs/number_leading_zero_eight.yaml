# 08: neither octal nor accepted as decimal (the same rule as 010).
# expect: number_leading_zero_eight.yaml:5:17: output.every: '08': a leading zero is not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 08}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
