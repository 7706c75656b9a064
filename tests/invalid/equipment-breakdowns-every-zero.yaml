sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: crane, radius: 2, speed: 1, route: [[10, 10], [90, 10]],
     breakdowns: {every: 0, repair: 10min}}
# expect: 5:26: error: equipment[0].breakdowns.every: the operating time between failures must have a positive mean
