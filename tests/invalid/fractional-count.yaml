sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
resources: {loader: {capacity: 1}}
fleets:
  - {id: trucks, count: 2.5, radius: 2, speed: 5, start_at: A, cycle: [{travel: [A, C]}]}
# expect: 9:25: error: fleets[0].count: expected a whole number, found '2.5'
