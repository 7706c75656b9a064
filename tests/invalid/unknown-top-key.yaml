sitesim: 1
sitee: {}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
# expect: 2:1: error: sitee: unknown key 'sitee' (did you mean 'site'?)
