sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: far, rect: {min: [90, 90], max: [120, 120]}}
# expect: 5:7: error: site.obstacles[0]: obstacle 'far' is not inside the site boundary
