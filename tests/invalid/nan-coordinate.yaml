sitesim: 1
site:
  boundary: [[0, 0], [.nan, 0], [100, 100], [0, 100]]
# expect: 3:23: error: site.boundary[1][0]: expected a finite number, found '.nan'
