# A negative standard deviation of the position noise.
# expect: feedback_noise_negative.yaml:10:32: feedback.noise.position_m: must be >= 0 (got -0.001)
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {noise: {position_m: -0.001}}
