# attack: a worker radius of -.inf
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: workers[0].radius: expected a finite number, found '-.inf'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
workers:
  - id: w
    radius: -.inf
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
