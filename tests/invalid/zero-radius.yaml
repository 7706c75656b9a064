sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
workers:
  - {id: w, radius: 0, speed: 1}
# expect: 8:21: error: workers[0].radius: must be positive (got 0)
