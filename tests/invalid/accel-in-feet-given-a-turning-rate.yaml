sitesim: 1
units: {length: ft}
site:
  boundary: [[0, 0], [300, 0], [300, 300], [0, 300]]
equipment:
  - {id: truck, radius: 6, speed: 15, route: [[30, 30], [270, 30]], accel: 3 deg/s}
# expect: 6:76: error: equipment[0].accel: expected an acceleration (a number in ft/s^2 or with a unit: m/s^2, ft/s^2), found a turning rate '3 deg/s'
