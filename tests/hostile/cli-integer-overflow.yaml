# attack: command-line integers beyond 64 bits, negative and in float notation
# args: run {file} -o {out} --seed 99999999999999999999999
# args: run {file} -o {out} --replications 99999999999999999999
# args: run {file} -o {out} --replications 1e400
# args: run {file} -o {out} --jobs abc
# exit: 2
# message: expects an integer (got '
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
