sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: office, rect: {min: [40, 40], max: [60, 60]}}
  roads:
    points: {a: [10, 10], b: [90, 10], c: [10, 50], d: [90, 50]}
    lanes: [[a, b], [a, c, d, b]]
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: a, cycle: [{travel: [a, b]}, {travel: [b, a]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 2}}
# expect: 8:25: error: site.roads.lanes[1][1]: leg 1 of the lane ('c' to 'd') crosses obstacle 'office', which is present throughout the run
