# attack: ESC/BEL/C1 control sequences in the scenario name (retitle the terminal, clear the screen) echoed by run's table; shown as \x escapes
# args: run {file} -o {out}
# exit: 0
# message: Esc\x1b]0;retitled\x07 CSI\xc2\x9b2J end
sitesim: 1
name: "Bell\a Esc\e]0;retitled\a CSI\u009b2J end"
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
