sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 60}],
     breakdowns: {every: 1h, repair: 10min, mttr: 5}}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 5:45: error: fleets[0].breakdowns.mttr: unknown key 'mttr' (allowed: every, repair)
