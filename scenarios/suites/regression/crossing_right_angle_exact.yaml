sitesim: 1
name: Worker crossing a truck's path at right angles (exact planner)
description: >
  Scripted truck: radius 2.5, 2 m/s along y = 50 from x = 0, at x = 100 at
  t = 50 s. Worker: radius 0.5, 1 m/s on the given path x = 100 from y = 10 to
  y = 90 (80 m), departing at 10 s, so the naive walk reaches the crossing
  (y = 50) at t = 50 s, together with the truck: one naive conflict.
  Combined radius R = 0.5 + 2.5 + 1 (buffer) = 4: at the crossing point the
  blocked window is 2R/V = 4 s (docs/spacetime.md).
  With s the worker's arc length, the forbidden region is the ellipse
  (2t - 100)^2 + (s - 40)^2 < 16. The earliest safe plan walks, stops, and
  leaves on the line t = s + c tangent to the region's far side:
  c = max_u [10 - u + sqrt(16 - u^2) / 2] = 10 + 2 sqrt(5) (at u = -8/sqrt 5).
  Arrival 80 + c = 94.472 s against 90 s naive: wait = 2 sqrt(5) = 4.4721 s.
  Tolerance 1% for the planner's numerical search.
units: {length: m}
site:
  boundary: [[0, 0], [240, 0], [240, 100], [0, 100]]
equipment:
  - id: truck
    radius: 2.5
    speed: 2.0
    route: [[0, 50], [220, 50]]
    pattern: once
    start: 0
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[100, 10], [100, 90]], depart: 10}
planning:
  velocity: exact
  safety_buffer: 1.0
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 1
  conflicts.naive: 1
  conflicts.residual: 0
  trips.mean_wait: {approx: 4.4721, rel: 0.01}
