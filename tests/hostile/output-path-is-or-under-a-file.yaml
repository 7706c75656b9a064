# attack: output paths through or onto the scenario file itself: a run directory that is a regular file, an output under a regular file; clear errors with the OS reason, the file untouched
# args: run {file} -o {file} --quiet
# exit: 2
# message: it exists and is not a directory
# args: sweep {file} --set run.seed=1,2 -o {file} --quiet
# exit: 2
# message: it exists and is not a directory
# args: plan {file} --json {file}/plan.json --quiet
# exit: 2
# message: /plan.json: Not a directory
# args: roadmap {file} --json {out}/r.json --svg {file}/r.svg --quiet
# exit: 2
# message: /r.svg: Not a directory
# args: check {file} --junit {file}/j.xml --quiet
# exit: 2
# message: /j.xml: Not a directory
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
