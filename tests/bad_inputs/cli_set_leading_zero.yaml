# --set values follow the same integer rule as the file.
# expect: --set output.every=010: output.every: '010': a leading zero is not accepted
# args: --set output.every=010
# position: none
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
