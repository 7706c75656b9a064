# attack: an expect.sweep asking sitesim check for a sweep of 900000 variants x 100000 replications
# args: check {file}
# exit: 2
# message: expect.sweep.set: the sweep has more than 20000 runs
# args: validate {file}
# exit: 0
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=1..900000
    replications: 100000
    trends:
      - {metric: makespan, trend: increasing}
