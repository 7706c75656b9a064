# attack: a subnormal coordinate and speed, values the outputs cannot round-trip
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: number out of range (a nonzero magnitude must be at least 1e-12
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
workers:
  - {id: w, radius: 0.5, speed: 5e-324, trips: [{from: [1e-310, 1], to: B}]}
