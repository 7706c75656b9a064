# attack: --slurm with an array size no integer holds, and one above the sweep's runs
# args: sweep {file} --set workers.w.speed=1,2 --slurm --tasks 99999999999999999999999 -o {out}
# exit: 2
# message: --tasks
# args: sweep {file} --set workers.w.speed=1,2 --replications 2 --slurm --tasks 5 -o {out}
# exit: 2
# message: --tasks 5 is more than the sweep's 4 runs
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
