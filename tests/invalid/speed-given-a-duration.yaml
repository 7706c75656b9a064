sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
equipment:
  - {id: truck, radius: 2, speed: 3 s, route: [A, B]}
# expect: 6:35: error: equipment[0].speed: expected a speed (a number in m/s or with a unit: m/s, km/h, mph, ft/s), found a duration '3 s'
