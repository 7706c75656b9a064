sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
equipment:
  - {id: truck, radius: 2, speed: 5, route: [[10, 10], [90, 10]], accel: 2 m}
# expect: 5:74: error: equipment[0].accel: expected an acceleration (a number in m/s^2 or with a unit: m/s^2, ft/s^2), found a length '2 m'
