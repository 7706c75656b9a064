sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
planning:
  search: roadmap
  velocity: paper
# expect: 9:13: error: planning.velocity: conflicts with search: roadmap (velocity: paper plans the given candidate paths; use search: paths)
