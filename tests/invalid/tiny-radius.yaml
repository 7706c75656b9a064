sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
workers:
  - {id: w, radius: 1e-13, speed: 1, trips: [{from: A, to: B}]}
# expect: 6:21: error: workers[0].radius: number out of range (a nonzero magnitude must be at least 1e-12; write 0 for zero): '1e-13'
