# feedback: with an open-loop schedule (there is no controller to feed).
# expect: feedback_open_loop.yaml:7:11: feedback: not allowed together with open_loop
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
feedback: {rate_hz: 100}
