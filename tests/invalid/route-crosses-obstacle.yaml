sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [A, B]}
# expect: 8:46: error: equipment[0].route[0]: leg 0 of the route crosses obstacle 'hut' (site.obstacles[0] at line 6, column 7), present from the start, while the leg may be driven
