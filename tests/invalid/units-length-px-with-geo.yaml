sitesim: 1
units: {length: px}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  geo: {origin: [48.85, 2.35]}
# expect: 2:17: error: units.length: unsupported length unit 'px': units.length is m or ft (plain numbers are in it); convert the file's lengths and speeds to one of them, or write each with its unit
