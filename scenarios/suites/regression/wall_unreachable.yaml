sitesim: 1
name: A wall splitting the site (unreachable trips)
description: >
  A fence from the bottom to the top boundary (x in [48, 52]) cuts the site in
  two; the worker's trips go from the west half to the east half, every 60 s
  from 0 until 600 s: departures 0, 60, ..., 540 = 10 trips, none of which can
  reach its goal (a grid flood fill finds two free regions). Each is counted
  as unreachable, not a crash; no conflicts.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points:
    west: [20, 50]
    east: [80, 50]
  obstacles:
    - id: fence
      rect: {min: [48, 0], max: [52, 100]}
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {from: west, to: east, every: 60, start: 0, until: 600}
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 10
  trips.unreachable: 10
  conflicts.naive: 0
  conflicts.residual: 0
