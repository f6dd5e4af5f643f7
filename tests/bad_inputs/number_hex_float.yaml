# A hexadecimal float (C99 0x1p-10): refused, the float rule is decimal.
# expect: number_hex_float.yaml:4:11: sim.dt: '0x1p-10': hexadecimal numbers are not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0x1p-10, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
