sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=100,200
    trends:
      - {metric: makespan, trend: increasing, spearman: 1.5}
# expect: 10:57: error: expect.sweep.trends[0].spearman: a rank correlation is between -1 and 1 (got 1.5)
