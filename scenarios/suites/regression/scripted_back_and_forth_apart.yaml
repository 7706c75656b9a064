sitesim: 1
name: Scripted back-and-forth truck that never comes near the walkway
description: >
  A truck (radius 2.5) shuttles between (20, 80) and (180, 80) with a 10 s
  dwell at each end; the crew walks the given path y = 20 every 30 s from 0
  until 300 s (10 trips). The closest approach is 80 - 20 - 2.5 - 0.5 = 57 m,
  far above the 1 m buffer: no naive conflict, no wait, no exposure.
units: {length: m}
site:
  boundary: [[0, 0], [200, 0], [200, 100], [0, 100]]
equipment:
  - id: shuttle
    radius: 2.5
    speed: 3.0
    route: [[20, 80], [180, 80]]
    pattern: back-and-forth
    dwell: 10
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[20, 20], [180, 20]], every: 30, start: 0, until: 300}
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 10
  conflicts.naive: 0
  conflicts.residual: 0
  conflicts.exposure: 0
  trips.total_wait: 0
