sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=100,200
    trends:
      - {metric: makespan, trend: increasing, over: [300, 100]}
# expect: 10:53: error: expect.sweep.trends[0].over: LOW must not exceed HIGH
