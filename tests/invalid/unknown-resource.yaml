sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    radius: 2
    speed: 5
    start_at: A
    cycle:
      - {use: loadr, duration: 2min}
      - {travel: [A, C]}
# expect: 15:15: error: fleets[0].cycle[0].use: unknown resource 'loadr' (did you mean 'loader'?)
