# attack: planning a worker path that is a single point repeated (length 0; a correct result: safe, arrives at departure)
# args: plan {file} --trip 0 --json {out}
# exit: 0
# message: w trip 0: safe, length 0, arrive 5
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
equipment:
  - {id: truck, radius: 2, speed: 2, route: [[50, 10], [50, 90]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {path: [[10, 20], [10, 20]], depart: 5}
run: {horizon: 1h}
