sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 1min}, {travel: [[10, 10], [90, 10]]}],
     breakdowns: {every: 1e-9, repair: 10min}}
activities:
  - {id: haul, work: {fleet: t, cycles: 1000}}
# expect: 5:26: error: fleets[0].breakdowns.every: the fleets' work would expect 76000000000000 breakdowns per replication (fleet 't': 76000000000000); at most 1000000 (each failure adds events and motion knots): lengthen 'every' to a realistic time between failures
