# attack: a C hex float 0x1p2000 (inf when parsed with strtod)
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: workers[0].speed: expected a number, found '0x1p2000'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
workers:
  - id: w
    radius: 0.5
    speed: 0x1p2000
    trips:
      - {from: A, to: B, depart: 0}
