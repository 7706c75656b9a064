sitesim: 1
name: Deterministic fleet, travel-bound
description: >
  Two trucks, one loader, fixed times: load L = 10 s, then 30 s out (300 m at
  10 m/s), 30 s dump, 30 s back: T = 90 s, cycle 100 s.
  Hand calculation: production = min(N / (L + T), 1 / L) = min(2/100, 1/10) =
  1/50 per s: the trucks are the bottleneck. Truck 1 loads at 0, 100, 200,
  ...; truck 2 waits 10 s once and then loads at 10, 110, 210, .... The 10
  cycles split 5 and 5; truck 2's fifth cycle ends at 10 + 5 x 100 = 510 s =
  makespan. Loader busy 10 x 10 = 100 s: utilisation 100 / 510.
  Only the first wait is non-zero: mean wait = 10 / 10 = 1 s.
units: {length: m}
site:
  boundary: [[0, 0], [400, 0], [400, 40], [0, 40]]
  points:
    pit: [20, 20]
    dump: [320, 20]
resources:
  loader: {capacity: 1}
fleets:
  - id: trucks
    count: 2
    radius: 2.0
    speed: 10.0
    start_at: pit
    cycle:
      - use: loader
        duration: 10
      - travel: [pit, dump]
      - delay: 30
      - travel: [dump, pit]
activities:
  - id: haul
    work: {fleet: trucks, cycles: 10}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: 510
  fleets.trucks.cycles: 10
  resources.loader.utilization: {approx: 0.19607843137, rel: 1.0e-6}
  resources.loader.mean_wait: {approx: 1, rel: 1.0e-6}
