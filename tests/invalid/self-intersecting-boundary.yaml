sitesim: 1
site:
  boundary: [[0, 0], [10, 10], [10, 0], [0, 10]]
# expect: 3:13: error: site.boundary: expected a simple polygon, but it is self-intersecting: edge 0 crosses edge 2
