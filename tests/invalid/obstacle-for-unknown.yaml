sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: road, rect: {min: [0, 40], max: [100, 50]}, for: worker}
# expect: 5:61: error: site.obstacles[0].for: expected one of all, workers, found 'worker' (did you mean 'workers'?)
