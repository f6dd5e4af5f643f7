# YAML 1.1 digit separators (1_0): not a whole number.
# expect: number_underscore_integer.yaml:5:17: output.every: '1_0': digit separators ('_') are not accepted
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
output: {every: 1_0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
