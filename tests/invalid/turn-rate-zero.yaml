sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
fleets:
  - {id: t, count: 1, footprint: {length: 8, width: 3}, speed: 10, start_at: [10, 10], turn_rate: 0,
     cycle: [{travel: [[10, 10], [90, 10]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 5:99: error: fleets[0].turn_rate: must be positive (got 0)
