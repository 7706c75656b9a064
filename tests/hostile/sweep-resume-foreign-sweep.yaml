# attack: --resume into the directory of another sweep (other replications): its records must not be mixed in
# setup: {sitesim} sweep {file} --set workers.w.speed=1,2 --replications 2 --quiet --shard 1/2 -o {work}/shard
# args: sweep {file} --set workers.w.speed=1,2 --replications 3 --quiet --shard 1/2 --resume -o {work}/shard
# args: sweep {file} --set workers.w.speed=1,2 --replications 3 --quiet --resume -o {work}/shard
# exit: 2
# message: cannot resume into
# message: the runs belong to different sweeps: --replications 2 vs 3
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
