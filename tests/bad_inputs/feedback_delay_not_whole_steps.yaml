# feedback.delay_s of 2.5 ms with dt 1 ms.
# expect: feedback_delay_not_whole_steps.yaml:10:21: feedback.delay_s: must be a whole number of steps of sim.dt
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {delay_s: 0.0025}
