sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, 2.35], rotate: 30}
# expect: 5:32: error: site.geo.rotate: unknown key 'rotate' (allowed: origin, rotation)
