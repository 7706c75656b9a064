# attack: a site 1e10 across: the sample count overflowed int, the roadmap had 0 vertices and the trip was "unreachable, start_unconnected" with exit 0
# args: validate {file}
# exit: 2
# message: take 20000000000 roadmap samples at spacing 2
# args: run {file} -o {out} --quiet
# exit: 2
# message: set planning.sample_spacing to at least 161000
sitesim: 1
site: {boundary: [[0,0],[1e10,0],[1e10,1e10],[0,1e10]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [1e9,1e9], to: [9e9,9e9], depart: 0}]}
