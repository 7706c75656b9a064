sitesim: 1
name: Deterministic fleet, loader-bound
description: >
  Two trucks, one loader, fixed times. Load L = 60 s; travel 10 s out, dump
  20 s, 10 s back, so the rest of the cycle is T = 40 s.
  Hand calculation (deterministic times): production =
  min(N / (L + T), 1 / L) = min(2/100, 1/60) = 1/60 per s, so the loader is
  the bottleneck and never idles once started. Load k ends at 60 k s; the
  10th (last) load ends at 600 s and its cycle at 600 + 40 = 640 s = makespan.
  Loader utilisation 600 / 640 = 0.9375. Fleet utilisation (busy, not
  queueing) = 10 cycles x 100 s / (2 units x 640 s) = 0.78125.
  Waiting for the loader: truck 2 waits 60 s for the first load; every later
  request waits 20 s (a truck is back after 100 s, the loader frees 120 s
  after its previous load began): 60 + 8 x 20 = 220 s over 10 requests, mean
  22 s; mean queue length (Little) = 220 / 640 = 0.34375.
units: {length: m}
site:
  boundary: [[0, 0], [200, 0], [200, 40], [0, 40]]
  points:
    pit: [20, 20]
    dump: [120, 20]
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
        duration: 60
      - travel: [pit, dump]
      - delay: 20
      - travel: [dump, pit]
activities:
  - id: haul
    work: {fleet: trucks, cycles: 10}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: 640
  fleets.trucks.cycles: 10
  resources.loader.utilization: {approx: 0.9375, rel: 1.0e-6}
  fleets.trucks.utilization: {approx: 0.78125, rel: 1.0e-6}
  resources.loader.mean_wait: {approx: 22, rel: 1.0e-6}
  resources.loader.mean_queue: {approx: 0.34375, rel: 1.0e-6}
  trips.count: 0
