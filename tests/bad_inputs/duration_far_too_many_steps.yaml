# A duration of 1e300 s at dt = 1 ms (1e303 steps): not "not a whole number of steps", too many.
# expect: duration_far_too_many_steps.yaml:4:28: sim.duration: too many steps: sim.duration / sim.dt = 1e+300 / 0.001 = 1e+303 steps
vehicle: configs/vehicle.yaml
sim: {dt: 0.001, duration: 1e300}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
