sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
planning: {sample_spacing: 2 m/s}
# expect: 5:28: error: planning.sample_spacing: expected a length (a number in m or with a unit: m, ft), found a speed '2 m/s'
