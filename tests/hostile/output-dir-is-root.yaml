# attack: -o / : replacing the output directory as a whole must never touch the root directory
# args: run {file} -o / --quiet
# exit: 2
# message: it is the root directory
# args: merge {out} -o / --quiet
# exit: 2
# message: it is the root directory
sitesim: 1
name: Worker crossing a truck's path at right angles (exact planner)
units: {length: m}
site:
  boundary: [[0, 0], [240, 0], [240, 100], [0, 100]]
equipment:
  - id: truck
    radius: 2.5
    speed: 2.0
    route: [[0, 50], [220, 50]]
    pattern: once
    start: 0
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[100, 10], [100, 90]], depart: 10}
planning:
  velocity: exact
  safety_buffer: 1.0
run:
  seed: 1
  horizon: 1h
