sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
workers:
  - {id: w, radius: 2 furlong, speed: 1.2}
# expect: 6:21: error: workers[0].radius: expected a length (a number in m or with a unit: m, ft), found '2 furlong' (unknown unit 'furlong')
