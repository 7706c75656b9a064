sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - {id: a, duration: 100}
expect:
  sweep:
    set: fleets.trucks.count
    trends:
      - {metric: makespan, trend: decreasing}
# expect: 8:10: error: expect.sweep.set: expected one sweep axis KEY=VALUES (as after --set), e.g. 'fleets.trucks.count=1..8', found 'fleets.trucks.count'
