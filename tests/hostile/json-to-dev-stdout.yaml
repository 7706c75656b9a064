# attack: --json /dev/stdout: /dev/stdout is a symbolic link into /proc; replacing it as a name would replace the system's /dev/stdout (as root), following it writes wherever fd 1 points
# args: plan {file} --json /dev/stdout
# exit: 2
# message: cannot write /dev/stdout: it is a symbolic link to an open file descriptor (/proc/self/fd/1)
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
