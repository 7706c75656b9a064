sitesim: 1
units: {length: px}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, 2.35]}
# expect: 6:8: error: site.geo: placing the site on the earth needs units.length to be a unit of length (m, cm, mm, km, ft, us-ft, in, yd, mi); got 'px'
