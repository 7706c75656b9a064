# attack: sample_spacing 1e-6 on a 100 x 100 site: 4e8 roadmap samples (bad_alloc before)
# args: validate {file}
# exit: 2
# message: planning.sample_spacing: the site's walls (400 long, the site 100 across) take 400000000 roadmap samples
# args: run {file} -o {out} --quiet
# exit: 2
# message: set planning.sample_spacing to at least 0.00161
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [10,10], to: [90,90], depart: 0}]}
planning: {sample_spacing: 1e-6}
