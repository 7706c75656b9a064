sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [A, C], pattern: back-n-forth}
# expect: 8:62: error: equipment[0].pattern: expected one of once, loop, back-and-forth, found 'back-n-forth' (did you mean 'back-and-forth'?)
