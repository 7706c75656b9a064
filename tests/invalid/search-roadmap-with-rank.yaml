sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
planning:
  rank: [conflicts, length]
  search: roadmap
# expect: 8:9: error: planning.rank: conflicts with search: roadmap (a rank other than [arrival] ranks the candidate paths of search: paths; use search: paths)
