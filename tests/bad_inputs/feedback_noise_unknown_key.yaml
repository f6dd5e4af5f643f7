# An unknown noise key.
# expect: feedback_noise_unknown_key.yaml:10:20: feedback.noise.altitude_m: unknown key
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {noise: {altitude_m: 0.1}}
