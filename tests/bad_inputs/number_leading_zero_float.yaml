# A float with a leading zero before its point (01.5): the leading-zero rule holds for floats too.
# expect: number_leading_zero_float.yaml:4:9: vehicle.mass: '01.5': a leading zero is not accepted
vehicle:
  mass: 01.5
  gravity: 9.81
