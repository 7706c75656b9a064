sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
run: {max_trips: 100000001}
# expect: 3:18: error: run.max_trips: must be at most 10000000 (got 100000001)
