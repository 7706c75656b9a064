sitesim: 1
site:
  boundary: [[0, 0], [10, 0]]
# expect: 3:13: error: site.boundary: expected at least 3 entries, found 2
