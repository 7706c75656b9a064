# attack: 1e-400 underflows to zero (or a denormal) while parsing
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: workers[0].radius: number out of range: '1e-400'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
workers:
  - id: w
    radius: 1e-400
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
