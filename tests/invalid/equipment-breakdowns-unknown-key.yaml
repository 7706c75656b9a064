sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: crane, radius: 2, speed: 1, route: [[10, 10], [90, 10]],
     breakdowns: {every: 1h, repair: 10min, mtbf: 5}}
# expect: 5:45: error: equipment[0].breakdowns.mtbf: unknown key 'mtbf' (allowed: every, repair)
