sitesim: 1
name: Finite-source loader queue (exponential loading)
description: >
  Three trucks, one loader with exponential loading (mean 1/mu = 60 s) and a
  deterministic rest of cycle 1/lambda = 120 s (40 s out, 40 s dump, 40 s back).
  Closed form (the finite-source queue, insensitive to the travel
  distribution): r = lambda / mu = 0.5,
  P0 = 1 / sum_{n=0..3} 3!/(3-n)! r^n = 1 / (1 + 1.5 + 1.5 + 0.75) = 1 / 4.75,
  loader utilisation U = 1 - P0 = 0.78947, production mu U = 0.013158 loads/s,
  so 2000 cycles take about 2000 / 0.013158 = 152000 s. The tolerances (4% and
  5%) allow for sampling error over 2000 cycles (a few per cent at most).
units: {length: m}
site:
  boundary: [[0, 0], [400, 0], [400, 40], [0, 40]]
  points:
    pit: [20, 20]
    dump: [220, 20]
resources:
  loader: {capacity: 1}
fleets:
  - id: trucks
    count: 3
    radius: 2.0
    speed: 5.0
    start_at: pit
    cycle:
      - use: loader
        duration: {exponential: {mean: 60}}
      - travel: [pit, dump]
      - delay: 40
      - travel: [dump, pit]
activities:
  - id: haul
    work: {fleet: trucks, cycles: 2000}
run:
  seed: 7
  horizon: 10d
expect:
  resources.loader.utilization: {approx: 0.78947, rel: 0.04}
  makespan: {approx: 152000, rel: 0.05}
  fleets.trucks.cycles: 2000
