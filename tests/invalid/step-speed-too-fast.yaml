sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10],
     cycle: [{travel: [[10, 10], [90, 10]], speed: 400}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 6:52: error: fleets[0].cycle[0].speed: must be at most 100 length units per second (got 400); no site vehicle or worker is faster (100 m/s is 360 km/h), so this is most likely a unit slip
