sitesim: 1
name: Worker crossing a truck's path at right angles (paper's greedy planner)
description: >
  The crossing of crossing_right_angle_exact.yaml with `velocity: paper`: the
  paper's procedure replaces the forbidden ellipse by its bounding box
  s in [36, 44], t in [48, 52] (paper Algorithm 2). The walker must stop
  before s = 36 (it reaches 36 at t = 46, outside the box) and wait until the
  box has passed (t = 52), then walk the remaining 44 m: arrival 96 s, wait
  6 s. The exact planner's 2 sqrt(5) = 4.472 s is a lower bound (it is
  optimal); 6 s is the box-based plan; the paper's procedure must lie in
  between and stay collision-free.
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
  velocity: paper
  safety_buffer: 1.0
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 1
  conflicts.naive: 1
  conflicts.residual: 0
  trips.mean_wait: {min: 4.47, max: 6.0001}
