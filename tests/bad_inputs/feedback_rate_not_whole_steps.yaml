# feedback.rate_hz of 300 Hz with dt 1 ms: 3.33 steps per controller period.
# expect: feedback_rate_not_whole_steps.yaml:10:21: feedback.rate_hz: must be a whole number of steps of sim.dt
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {rate_hz: 300}
