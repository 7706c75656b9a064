sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: activities.a.duration=100,200
    trends: []
# expect: 9:13: error: expect.sweep.trends: expected at least 1 entries, found 0
