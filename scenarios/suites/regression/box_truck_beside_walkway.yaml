sitesim: 1
name: A box truck driving beside the walkway (no conflict; as a disk it would block)
description: >
  A 10 m x 3 m truck (footprint) drives along y = 13 from x = 95 to x = 5
  and back at 2 m/s while the worker (radius 0.5, buffer 0.5: r = 1) walks
  y = 10 from x = 10 to x = 90 at 1 m/s. The truck's near side is at
  y = 13 - 1.5 = 11.5, 1.5 m from the walkway > r: never a conflict, so the
  plan walks straight through (wait 0, arrival 80 s). As the circumscribed
  disk (radius sqrt(25 + 2.25) = 5.22 m, R = 6.22 m > 3 m) it would meet
  the worker.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 30], [0, 30]]
equipment:
  - id: box-truck
    footprint: {length: 10, width: 3}
    speed: 2.0
    route: [[95, 13], [5, 13]]
    pattern: back-and-forth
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
  conflicts.naive: 0
  conflicts.residual: 0
  trips.mean_wait: 0
