# A vehicle path holding a newline (a YAML escape): the message shows it escaped, on one line.
# expect: file_vehicle_newline_in_name.yaml:3:10: vehicle: 'companions/no\nsuch.yaml': cannot read: No such file or directory
vehicle: "companions/no\nsuch.yaml"
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
