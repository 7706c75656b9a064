sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
    - {id: hut, rect: {min: [70, 70], max: [80, 80]}}
# expect: 7:12: error: site.obstacles[1].id: duplicate obstacle id 'hut'
