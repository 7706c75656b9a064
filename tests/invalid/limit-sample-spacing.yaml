sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
planning: {sample_spacing: 1e-6}
# expect: 3:28: error: planning.sample_spacing: the site's walls (400 long, the site 100 across) take 400000000 roadmap samples at spacing 1e-06; the roadmap takes at most 250000: set planning.sample_spacing to at least 0.00161
