sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  roads:
    points: {a: [10, 10], b: [90, 10]}
    lanes: [[a, bb]]
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: a, cycle: [{travel: [a, b]}, {travel: [b, a]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 2}}
# expect: 6:17: error: site.roads.lanes[0][1]: unknown road point 'bb' (did you mean 'b'?)
