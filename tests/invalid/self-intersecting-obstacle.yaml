sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: bow, polygon: [[10, 10], [20, 20], [20, 10], [10, 20]]}
# expect: 5:26: error: site.obstacles[0].polygon: expected a simple polygon, but it is self-intersecting: edge 0 crosses edge 2
