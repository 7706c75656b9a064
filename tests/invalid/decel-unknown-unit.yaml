sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
fleets:
  - {id: t, count: 1, radius: 2, speed: 10, start_at: [10, 10], accel: 1 ft/s^2, decel: 2 m/s^3,
     cycle: [{travel: [[10, 10], [90, 10]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 5:89: error: fleets[0].decel: expected an acceleration (a number in m/s^2 or with a unit: m/s^2, ft/s^2), found '2 m/s^3' (unknown unit 'm/s^3')
