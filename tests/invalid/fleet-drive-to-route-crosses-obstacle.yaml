sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {yard: [50, 10], a: [10, 90], b: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [30, 30], max: [70, 60]}}
fleets:
  - {id: trucks, count: 1, radius: 1, speed: 5, start_at: yard, cycle: [{travel: [[50, 90], b, a]}]}
activities:
  - {id: haul, work: {fleet: trucks, cycles: 3}}
# expect: 8:83: error: fleets[0].cycle[0].travel[0]: the drive from start_at to the route's first point crosses obstacle 'hut' (site.obstacles[0] at line 6, column 7), present from the start, while the leg may be driven
