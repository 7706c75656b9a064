# attack: an ESC sequence in an obstacle id that the loader quotes in its error message (load_or_exit prints it); the id rule refuses it and names the character, never echoing it raw
# args: run {file} -o {out} --quiet
# exit: 2
# message: an id must not contain control characters (found U+001B)
# args: validate {file}
# exit: 2
# message: an id must not contain control characters (found U+001B)
sitesim: 1
name: Worker crossing a truck's path at right angles (exact planner)
units: {length: m}
site:
  obstacles:
    - id: "wall\e[2J\e[31m"
      rect: {min: [90, 40], max: [110, 60]}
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
