sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, -180.25]}
# expect: 5:25: error: site.geo.origin[1]: longitude must be in [-180, 180] degrees (got -180.25)
