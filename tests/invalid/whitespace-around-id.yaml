sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
workers:
  - {id: " bob", radius: 0.5, speed: 1}
# expect: 6:10: error: workers[0].id: id ' bob' must not start or end with whitespace
