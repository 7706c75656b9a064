sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10],
     cycle: [{travel: [[10, 10], [90, 10]], speed: 4}, {delay: 60, speed: 4}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 6:75: error: fleets[0].cycle[1].speed: 'speed' belongs to a 'travel' or 'reverse' step
