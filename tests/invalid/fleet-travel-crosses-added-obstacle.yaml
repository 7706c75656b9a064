sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {gate: [5, 50], loader: [95, 50]}
  obstacles:
    - {id: pump, rect: {min: [40, 45], max: [60, 55]}, initially: absent}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    radius: 1
    speed: 5
    start_at: gate
    cycle:
      - {travel: [gate, loader, gate]}
      - {use: loader, duration: 60}
activities:
  - {id: haul, work: {fleet: trucks, cycles: 50}}
  - {id: pour, duration: 2h, layout: {add: [pump]}}
# expect: 15:19: error: fleets[0].cycle[0].travel[0]: leg 0 of the route crosses obstacle 'pump' (site.obstacles[0] at line 6, column 7), which activity 'pour' (line 19, column 5) adds, while the leg may be driven
# expect: 15:25: error: fleets[0].cycle[0].travel[1]: leg 1 of the route crosses obstacle 'pump' (site.obstacles[0] at line 6, column 7), which activity 'pour' (line 19, column 5) adds, while the leg may be driven
