sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
run: {seed: 1}
run: {seed: 2}
# expect: 5:1: error: run: duplicate key 'run'
