sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  roads:
    points: {a: [10, 10], b: [90, 10], c: [90, 10]}
    lanes: [[a, b], [b, c]]
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: a, cycle: [{travel: [a, b]}, {travel: [b, a]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 2}}
# expect: 6:25: error: site.roads.lanes[1][1]: leg 0 of the lane has zero length ('b' and 'c' are at the same place)
