sitesim: 1
name: Truck parked on the walkway for the whole run (unavoidable)
description: >
  A truck (radius 2.5) drives from (50, 10) to (50, 12) in 1 s and stands there for the rest of the run.
  The worker's given path runs along y = 10 from x = 10 to x = 90. With
  R = 0.5 + 2.5 + 1 = 4 and the truck 2 m off the path, every pass is within
  R for |x - 50| < sqrt(16 - 4) = 3.4641 m: no waiting helps, so the plan
  is unavoidable. The least exposure walks straight through at full speed
  (1 m/s): exposure = 2 sqrt(12) = 6.9282 s, one residual conflict, the same
  one the naive walk has. Waiting does not lower the exposure, but a plan may
  still wait outside the zone; it must arrive within the trip's window
  (max(10 x 80, 80 + 3600) = 3680 s after departure): wait <= 3600 s.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 30], [0, 30]]
equipment:
  - id: parked-truck
    radius: 2.5
    speed: 2.0
    route: [[50, 10], [50, 12]]
    pattern: once
    start: 0
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[10, 10], [90, 10]], depart: 0}
planning:
  velocity: exact
  safety_buffer: 1.0
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 1
  trips.unreachable: 0
  conflicts.naive: 1
  conflicts.residual: 1
  conflicts.exposure: {approx: 6.9282, rel: 0.02}
  trips.mean_wait: {max: 3600}
