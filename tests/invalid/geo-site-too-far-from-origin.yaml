sitesim: 1
site:
  geo: {origin: [48.85, 2.35]}
  boundary: [[0, 0], [150000, 0], [150000, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
planning: {sample_spacing: 2000}
# expect: 3:8: error: site.geo: the site reaches 150.1 km from site.geo.origin (its point (0, 0)); a site placed on the earth must lie within 100 km of it
