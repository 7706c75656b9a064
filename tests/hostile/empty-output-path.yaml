# attack: an empty output path: -o "" used to write into the current directory or "/" (run, sweep, merge), --json= beside nothing
# args: run {file} --output= --quiet
# exit: 2
# message: --output expects a path (got an empty one)
# args: sweep {file} --set run.seed=1,2 --output= --quiet
# exit: 2
# message: --output expects a path (got an empty one)
# args: merge {out} --output= --quiet
# exit: 2
# message: --output expects a path (got an empty one)
# args: plan {file} --json= --quiet
# exit: 2
# message: --json expects a path (got an empty one)
# args: plan {file} --json {out}/p.json --svg= --quiet
# exit: 2
# message: --svg expects a path (got an empty one)
# args: roadmap {file} --json= --quiet
# exit: 2
# message: --json expects a path (got an empty one)
# args: check {file} --junit= --quiet
# exit: 2
# message: --junit expects a path (got an empty one)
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
