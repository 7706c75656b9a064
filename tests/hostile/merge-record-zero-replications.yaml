# attack: every record's fingerprint says 0 replications (the fingerprint is compared across records, not checksummed): no division by zero
# setup: {sitesim} sweep {file} --set workers.w.speed=1,2 --replications 2 --quiet --shard 1/1 -o {work}/shard
# setup: sed -i 's/"replications": 2,/"replications": 0,/' {work}/shard/runs/run-00000*.json
# args: merge {work}/shard -o {out}
# exit: 2
# message: field 'replications' is out of range (1 to 100000, got 0)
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
