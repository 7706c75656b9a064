sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=100,200
    trends:
      - {metric: makespan, trend: increasin}
# expect: 10:35: error: expect.sweep.trends[0].trend: expected one of increasing, decreasing, found 'increasin' (did you mean 'increasing'?)
