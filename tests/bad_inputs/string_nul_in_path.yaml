# A NUL in a path string (a YAML escape): it would cut the path at configs/vehicle.yaml; refused.
# expect: string_nul_in_path.yaml:3:10: vehicle: a NUL character (\0) is not allowed in a string (at character 21 of 'configs/vehicle.yaml\x00junk')
vehicle: "configs/vehicle.yaml\0junk"
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
