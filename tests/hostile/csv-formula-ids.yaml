# attack: ids that a spreadsheet runs as formulas (=, +, -, @) in trips.csv and conflicts.csv; the cells get a leading ' (the bytes are checked by tests/apps/output_files_test.cpp)
# args: run {file} -o {out}
# exit: 0
# message: Formula ids
sitesim: 1
name: Formula ids
units: {length: m}
site:
  boundary: [[0, 0], [240, 0], [240, 100], [0, 100]]
equipment:
  - id: "@SUM(1+1)*cmd|' /C calc'!A0"
    radius: 2.5
    speed: 2.0
    route: [[0, 50], [220, 50]]
    pattern: once
    start: 0
workers:
  - id: "+HYPERLINK(\"http://example\")"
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
