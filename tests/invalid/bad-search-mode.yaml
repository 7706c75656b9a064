sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
planning: {search: sipp}
# expect: 7:20: error: planning.search: expected one of roadmap, paths, found 'sipp'
