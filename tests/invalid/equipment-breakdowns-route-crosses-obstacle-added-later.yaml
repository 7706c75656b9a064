sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: pad, rect: {min: [40, 45], max: [60, 55]}, initially: absent}
equipment:
  - {id: roller, radius: 1, speed: 10, route: [[10, 50], [90, 50]], breakdowns: {every: 4, repair: 100}}
activities:
  - {id: wait, duration: 30}
  - {id: pour, after: [wait], duration: 1h, layout: {add: [pad]}}
# Without breakdowns the 8 s drive ends long before the pad goes up at 30 s; repairs can push it past that.
# expect: 7:48: error: equipment[0].route[0]: leg 0 of the route crosses obstacle 'pad' (site.obstacles[0] at line 5, column 7), which activity 'pour' (line 10, column 5) adds, while the leg may be driven
