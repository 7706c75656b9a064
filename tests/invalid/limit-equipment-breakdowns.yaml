sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: gate, radius: 2, speed: 1, route: [[10, 90], [90, 90]]}
  - {id: crane, radius: 2, speed: 1, route: [[10, 10], [90, 10]], pattern: loop, start: 100,
     breakdowns: {every: 1e-4, repair: 10min}}
run: {horizon: 1000}
# expect: 6:26: error: equipment[1].breakdowns.every: the equipment's motion would expect 9000000 breakdowns per replication (equipment 'crane': 9000000); at most 1000000 (each failure adds events and motion knots): lengthen 'every' to a realistic time between failures
