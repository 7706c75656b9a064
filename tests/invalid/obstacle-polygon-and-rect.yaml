sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: both, rect: {min: [1, 1], max: [2, 2]}, polygon: [[1, 1], [2, 1], [2, 2]]}
# expect: 5:7: error: site.obstacles[0]: needs exactly one of 'polygon' or 'rect'
