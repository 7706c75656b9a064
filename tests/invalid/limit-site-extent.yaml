sitesim: 1
site: {boundary: [[0, 0], [1e10, 0], [1e10, 1e10], [0, 1e10]]}
# expect: 2:18: error: planning.sample_spacing: the site's walls (40000000000 long, the site 10000000000 across) take 20000000000 roadmap samples at spacing 2; the roadmap takes at most 250000: set planning.sample_spacing to at least 161000
