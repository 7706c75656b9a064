sitesim: 1
name: Paper case study IV.A, material supply C -> D (paper planner)
description: >
  The paper's printed worker trajectory C -> D (length 124.25: sum of its 8
  legs), walked at 2 units/s (naive 62.1 s), against the dump truck going
  back and forth between A = (50, 40) and B = (100, 65) at 1.8 units/s with a
  disk footprint of radius 7.5 (docs/spacetime.md: the paper's "radius" 15 is the
  diameter) and no extra buffer. The paper's Figure 3: one forbidden region
  about s in [18, 33], t in [15, 24]; the worker stops before it (it reaches
  s = 18 at t = 9) and waits until it has passed (t = 24), then walks the
  remaining 106 units (53 s): arrival about 76-77 s, i.e. a wait of about
  14-15 s. The return crossing (near s = 25, t = 43) is already passed.
  Expectations: one naive conflict at least, none left after planning, and
  a wait within 12-17 s (the reconstruction of the figure is approximate).
units: {length: ft}
site:
  boundary: [[0, 0], [140, 0], [140, 140], [0, 140]]
  points:
    A: [50, 40]
    B: [100, 65]
equipment:
  - id: dump-truck
    radius: 7.5
    speed: 1.8
    route: [A, B]
    pattern: back-and-forth
    start: 0
workers:
  - id: material-supply
    radius: 0.5
    speed: 2.0
    trips:
      - path: [[71, 42], [82.5, 42], [82.5, 55], [72.5, 63.34], [72.5, 115.88], [80, 121.06], [90, 124.5], [95, 124.5], [95, 115]]
        depart: 0
planning:
  velocity: paper
  safety_buffer: 0
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 1
  conflicts.naive: {min: 1}
  conflicts.residual: 0
  trips.mean_wait: {min: 12, max: 17}
