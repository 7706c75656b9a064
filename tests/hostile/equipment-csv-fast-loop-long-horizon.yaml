# attack: a scripted loop with a 1 s cycle over a 30-year horizon: equipment.csv must not list a billion knots of the repeated motion (it lists the trips' windows)
# args: run {file} -o {out} --quiet --no-report
# exit: 0
# timeout: 60
# memory: 1024
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
equipment:
  - {id: spinner, radius: 1, speed: 80, route: [[40, 40], [60, 40], [60, 60], [40, 60]], pattern: loop}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {path: [[10, 10], [10, 90]], depart: 600000000}
run: {horizon: 1000000000}
