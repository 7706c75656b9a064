sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {rotation: 30}
# expect: 5:8: error: site.geo.origin: missing required key 'origin'
