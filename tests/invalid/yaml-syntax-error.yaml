sitesim: 1
site:
  boundary: [[0, 0], [100, 0]
  points: {A: [1, 1]}
# expect: 4:3: error: YAML syntax error: end of sequence flow not found
