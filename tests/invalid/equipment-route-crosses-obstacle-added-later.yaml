sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: pad, rect: {min: [40, 45], max: [60, 55]}, initially: absent}
equipment:
  - {id: roller, radius: 1, speed: 1, route: [[10, 50], [90, 50]], start: 0}
activities:
  - {id: wait, duration: 30}
  - {id: pour, after: [wait], duration: 1h, layout: {add: [pad]}}
# expect: 7:47: error: equipment[0].route[0]: leg 0 of the route crosses obstacle 'pad' (site.obstacles[0] at line 5, column 7), which activity 'pour' (line 10, column 5) adds, while the leg may be driven
