sitesim: 1
name: Precedence network with lags
description: >
  Fixed durations. a: 0 to 2 h. b after a with a 30 min lag: 9000 to 12600 s.
  c after a: 7200 to 18000 s (3 h). d after b and c: starts at max(12600,
  18000) = 18000 s and lasts 15 min: makespan 18900 s (critical path a-c-d).
units: {length: m}
site:
  boundary: [[0, 0], [50, 0], [50, 50], [0, 50]]
activities:
  - id: a
    duration: 2h
  - id: b
    after: [{id: a, lag: 30min}]
    duration: 1h
  - id: c
    after: [a]
    duration: 3h
  - id: d
    after: [b, c]
    duration: 15min
run:
  seed: 1
  horizon: 2d
expect:
  makespan: 18900
  activities.b.start: 9000
  activities.b.finish: 12600
  activities.c.finish: 18000
  activities.d.start: 18000
  trips.count: 0
