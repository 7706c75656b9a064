sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
equipment:
  - {id: truck, radius: 2, speed: 5, route: [[10, 10], [90, 10]], decel: 2}
# expect: 5:74: error: equipment[0].decel: 'decel' needs 'accel' (a vehicle without it changes speed at once)
