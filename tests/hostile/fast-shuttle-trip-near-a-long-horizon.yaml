# attack: a shuttle with a 1 s cycle over a 1e7 s horizon and one trip near its end: the report's replay, sweeps and checks must not expand ten million cycles
# args: run {file} -o {out} --quiet
# exit: 0
# args: sweep {file} --set workers.w.speed=1,2 -o {out} --quiet
# exit: 0
# args: check {file}
# exit: 0
# message: 2 expectations in 1 scenario: 2 passed, 0 failed
# memory: 512
# timeout: 60
sitesim: 1
name: fast shuttle
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
equipment:
  - {id: shuttle, radius: 1, speed: 100, route: [[50, 20], [50, 70]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B, depart: 9999000}
run: {horizon: 10000000, seed: 1}
expect:
  trips.count: 1
  trips.past_horizon: 1
