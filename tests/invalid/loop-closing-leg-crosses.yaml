sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [[10, 10], [90, 10], [90, 90]], pattern: loop}
# expect: 7:66: error: equipment[0].route[2]: leg 2 of the route crosses obstacle 'hut' (site.obstacles[0] at line 5, column 7), present from the start, while the leg may be driven
