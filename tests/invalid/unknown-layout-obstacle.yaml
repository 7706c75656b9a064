sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
activities:
  - {id: a, duration: 1h, layout: {add: [shed]}}
# expect: 8:42: error: activities[0].layout.add[0]: unknown obstacle 'shed' (known: hut)
