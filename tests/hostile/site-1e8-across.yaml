# attack: a site 1e8 across at the default sample spacing: 2e8 roadmap samples (bad_alloc before)
# args: validate {file}
# exit: 2
# message: take 200000000 roadmap samples at spacing 2; the roadmap takes at most 250000
# args: run {file} -o {out} --quiet
# exit: 2
# message: set planning.sample_spacing to at least
sitesim: 1
site: {boundary: [[0,0],[1e8,0],[1e8,1e8],[0,1e8]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [10,10], to: [9e7,9e7], depart: 0}]}
