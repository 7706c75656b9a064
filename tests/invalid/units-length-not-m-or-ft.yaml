sitesim: 1
units: {length: mm}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
# expect: 2:17: error: units.length: unsupported length unit 'mm': units.length is m or ft (plain numbers are in it); convert the file's lengths and speeds to one of them, or write each with its unit
