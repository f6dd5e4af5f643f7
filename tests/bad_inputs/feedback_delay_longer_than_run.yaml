# feedback.delay_s of 2 s in a 1 s run.
# expect: feedback_delay_longer_than_run.yaml:10:21: feedback.delay_s: must be shorter than the run
vehicle: configs/vehicle.yaml
gains: configs/gains.yaml
sim: {dt: 0.001, duration: 1.0}
reference:
  waypoints:
    - {t: 0.0, position: [0.0, 0.0, 1.0]}
initial: {position: [0.0, 0.0, 1.0]}
feedback: {delay_s: 2.0}
