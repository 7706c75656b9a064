sitesim: 1
site:
  boundary: [[0, 0], [100, 0]
# expect: 4:1: error: YAML syntax error: end of sequence flow not found
