sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
activities:
  - {id: a, after: [c], duration: 1h}
  - {id: b, after: [a], duration: 1h}
  - {id: c, after: [b], duration: 1h}
# expect: 8:5: error: activities: precedence cycle (each must finish before the next starts): a -> b -> c -> a
