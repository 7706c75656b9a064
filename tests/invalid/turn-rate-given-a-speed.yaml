sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
fleets:
  - {id: t, count: 1, footprint: {length: 8, width: 3}, speed: 10, start_at: [10, 10], turn_rate: 5 m/s,
     cycle: [{travel: [[10, 10], [90, 10]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 5:99: error: fleets[0].turn_rate: expected a turning rate (a number in deg/s or with a unit: deg/s, rad/s), found a speed '5 m/s'
