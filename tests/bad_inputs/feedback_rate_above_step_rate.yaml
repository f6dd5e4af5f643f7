# feedback.rate_hz of 2000 Hz with dt 1 ms: faster than the physics.
# expect: feedback_rate_above_step_rate.yaml:10:21: feedback.rate_hz: must be a whole number of steps of sim.dt
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {rate_hz: 2000}
