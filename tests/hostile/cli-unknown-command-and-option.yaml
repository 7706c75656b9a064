# attack: an unknown command, an unknown option, an option without its value
# args: frobnicate {file}
# exit: 2
# message: sitesim: error: unknown command 'frobnicate'
# args: run {file} --bogus
# exit: 2
# message: sitesim run: error: unknown option '--bogus'
# args: run {file} -o
# exit: 2
# message: option --output needs a value
# args: run
# exit: 2
# message: sitesim run: error: expected exactly one scenario file
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
equipment:
  - {id: truck, radius: 2, speed: 2, route: [[50, 10], [50, 90]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
run: {horizon: 10min, seed: 1}
