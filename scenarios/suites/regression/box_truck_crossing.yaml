sitesim: 1
name: A box truck crossing the walkway at a right angle (exact plan)
description: >
  A 10 m x 3 m truck (footprint, heading -y) drives from (50, 50) to (50, 2)
  at 2 m/s from t = 20 s: its centre passes y = 10 at t = 40 s. The worker
  (radius 0.5, buffer 0.5: r = 1) walks y = 10 from x = 10 to x = 90 at
  1 m/s from t = 0, so s = x - 10. The forbidden region is the rounded
  rectangle |s - 40| < 1.5 + 1, |t - 40| < (5 + sqrt(1 - max(0, |s - 40| -
  1.5)^2)) / 2. The naive walk (t = s) meets it at s = 40, t = 40: one naive
  conflict. The earliest plan waits until the MOVE line t = s + tau clears
  the region's top: tau = max (t - s) over the region = 4 + max over u in
  [0, 1] of (u + sqrt(1 - u^2) / 2) = 4 + sqrt(5) / 2 = 5.1180 s (on the
  rounded corner, u = 38.5 - s = 2 / sqrt(5)). So it arrives at 85.118 s
  after a 5.118 s wait, with no residual conflict. (As the circumscribed
  5.22 m disk the truck would block |s - 40| < 6.22 and the wait would be
  longer.)
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
equipment:
  - id: box-truck
    footprint: {length: 10, width: 3}
    speed: 2.0
    route: [[50, 50], [50, 2]]
    pattern: once
    start: 20
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[10, 10], [90, 10]], depart: 0}
planning:
  velocity: exact
  safety_buffer: 0.5
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 1
  trips.unreachable: 0
  conflicts.naive: 1
  conflicts.residual: 0
  trips.mean_wait: {approx: 5.1180, rel: 0.001}
