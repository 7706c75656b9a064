# attack: a truck whose route is one point repeated (a zero-length back-and-forth period) and worker paths with zero-length legs (a correct result: the truck is parked)
# args: run {file} -o {out}
# exit: 0
# message: trips.count                              3
# timeout: 30
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50], P: [50, 50]}
equipment:
  - {id: parked, radius: 2, speed: 2, route: [P, P, P], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
      - {path: [[10, 10], [10, 10], [20, 10], [20, 10], [20, 10], [30, 10]], depart: 0}
      - {path: [[10, 20], [10, 20]], depart: 5}
run: {horizon: 1h}
