sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [91.5, 2.35], rotation: 90}
# expect: 5:18: error: site.geo.origin[0]: latitude must be in [-90, 90] degrees (got 91.5)
