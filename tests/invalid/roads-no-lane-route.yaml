sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  roads:
    points: {a: [10, 10], b: [90, 10]}
    lanes:
      - {points: [a, b], one_way: true}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: a, cycle: [{travel: [a, b]}, {travel: [b, a]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 2}}
# expect: 9:97: error: fleets[0].cycle[1].travel[1]: no lane route from 'b' to 'a' in any layout (site.roads.lanes; mind one_way lanes)
