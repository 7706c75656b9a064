sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
activities:
  - {id: dig, duration: 1h}
  - {id: pour, after: [dgi], duration: 1h}
# expect: 9:24: error: activities[1].after[0]: unknown activity 'dgi' (did you mean 'dig'?)
