# A duration of 2^53 + 2^11 steps of 1 us: more steps than a run can count (t = k dt in a double).
# expect: duration_too_many_steps.yaml:4:27: sim.duration: too many steps: sim.duration / sim.dt = 9007199256 / 1e-06 = 9.0072e+15 steps, more than the 2^53 = 9007199254740992 a run can count
vehicle: configs/vehicle.yaml
sim: {dt: 1e-6, duration: 9007199256}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
