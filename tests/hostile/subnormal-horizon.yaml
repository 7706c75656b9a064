# attack: a subnormal horizon passes validate, then run failed after the simulation with stod
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: run.horizon: duration out of range (a nonzero duration must be at least 1e-12 s
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: a, duration: 10}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{from: A, to: B, depart: 0}]}
run: {horizon: 1e-320}
