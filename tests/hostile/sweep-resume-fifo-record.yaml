# attack: --resume over a FIFO planted as a record (must neither block on it nor write into it)
# setup: {sitesim} sweep {file} --set workers.w.speed=1,2 --replications 2 --quiet --shard 1/1 -o {work}/shard
# setup: rm {work}/shard/runs/run-000001.json && mkfifo {work}/shard/runs/run-000001.json
# args: sweep {file} --set workers.w.speed=1,2 --replications 2 --quiet --shard 1/1 --resume -o {work}/shard
# exit: 2
# message: run-000001.json: a run record must be a regular file, not a FIFO
# timeout: 20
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
