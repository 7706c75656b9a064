sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [A, C], start: 1h, until: 30min}
# expect: 8:71: error: equipment[0].until: must be after 'start' (got until 1800 s, start 3600 s)
