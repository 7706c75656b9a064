# attack: a --set range of 100 million values (a sweep of 10^8 variants)
# args: sweep {file} --set workers.w.speed=1..100000000 -o {out}
# args: sweep {file} --set workers.w.speed=1..100000000 --list-runs
# exit: 2
# message: range 1..100000000 has more than 1000000 values
# memory: 512
# timeout: 20
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
equipment:
  - {id: truck, radius: 2, speed: 2, route: [[50, 10], [50, 90]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
run: {horizon: 10min, seed: 1}
