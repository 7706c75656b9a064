sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
planning: {search: roadmap, alternatives: 3}
# expect: 7:43: error: planning.alternatives: conflicts with search: roadmap (alternatives counts the candidate paths of search: paths; use search: paths)
