sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, 2.35, 35]}
# expect: 5:17: error: site.geo.origin: expected [latitude, longitude] in degrees, found a list of 3
