sitesim: 1
site:
  boundary: [[0, 0], [10, 0], [10, 0], [0, 10], [0, 0]]
# expect: 3:13: error: site.boundary: expected a simple polygon, but it has a repeated consecutive point at index 2
