sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [1, two]}
# expect: 4:19: error: site.points.A[1]: expected a number, found 'two'
