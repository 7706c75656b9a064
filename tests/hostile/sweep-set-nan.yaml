# attack: NaN and 1e400 given on the command line with --set
# args: sweep {file} --set run.horizon=.nan -o {out}
# args: sweep {file} --set run.horizon=1e400 -o {out}
# exit: 2
# message: (from --set run.horizon)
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
