sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=100,200
    trends:
      - {metric: makespam, trend: increasing}
# expect: 10:18: error: expect.sweep.trends[0].metric: unknown metric 'makespam' (a sweep.csv metric, a path into summary.json; did you mean 'makespan'?)
