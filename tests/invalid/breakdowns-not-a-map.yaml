sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 60}], breakdowns: 1h}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 4:99: error: fleets[0].breakdowns: expected a map, found '1h'
