sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, 2.35], rotation: 400}
# expect: 5:42: error: site.geo.rotation: rotation (the compass bearing of the site's +x axis) must be in [-360, 360] degrees (got 400)
