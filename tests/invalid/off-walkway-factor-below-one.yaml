sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
planning: {off_walkway_factor: 0.5}
# expect: 3:32: error: planning.off_walkway_factor: must be at least 1 (a route's length off the walkways counts this many times; got 0.5)
