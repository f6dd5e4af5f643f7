# A whole-subtree --set after a key inside it would drop that key: refused (docs/cli.md).
# expect: --set vehicle=configs/vehicle.yaml: vehicle: would replace all of vehicle, inside which the earlier --set vehicle.mass=0.5 set vehicle.mass
# args: --set vehicle.mass=0.5 --set vehicle=configs/vehicle.yaml
# position: none
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
