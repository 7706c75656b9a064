sitesim: 1
site:
  boundary: [[0, 0], [1e300, 0], [100, 100], [0, 100]]
# expect: 3:23: error: site.boundary[1][0]: number out of range (magnitude must not exceed 1e12): '1e300'
