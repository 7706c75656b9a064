# attack: every record's fingerprint claims 400 billion runs: the missing-run list must not be sized by it
# setup: {sitesim} sweep {file} --set workers.w.speed=1,2 --replications 2 --quiet --shard 1/1 -o {work}/shard
# setup: sed -i 's/"runs": 4$/"runs": 400000000000/' {work}/shard/runs/run-00000*.json
# args: merge {work}/shard -o {out}
# exit: 2
# message: the record says the sweep has 400000000000 runs, but its --set specs and replications make 4
# memory: 512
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
