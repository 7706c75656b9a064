sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
planning: {alternatives: 101}
run: {seed: -1, replications: 0}
# expect: 5:26: error: planning.alternatives: must be at most 100 (got 101)
# expect: 6:13: error: run.seed: must not be negative (got -1)
# expect: 6:31: error: run.replications: must be positive (got 0)
