sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: Bb}
# expect: 12:23: error: workers[0].trips[0].to: unknown point 'Bb' (did you mean 'B'?)
