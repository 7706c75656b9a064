sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [A]}
# expect: 8:45: error: equipment[0].route: expected at least 2 entries, found 1
