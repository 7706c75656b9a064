sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: box, rect: {min: [50, 50], max: [40, 60]}}
# expect: 5:23: error: site.obstacles[0].rect: needs min < max in both x and y
