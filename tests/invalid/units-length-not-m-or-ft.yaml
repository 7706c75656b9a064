sitesim: 1
units: {length: mm}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
