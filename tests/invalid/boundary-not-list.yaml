sitesim: 1
site:
  boundary: 12
# expect: 3:13: error: site.boundary: expected a list, found '12'
