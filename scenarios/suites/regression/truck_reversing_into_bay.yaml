sitesim: 1
name: A truck reversing into a loading bay past a walkway (its reversing zone delays the crew)
description: >
  A 9 m x 2.5 m truck (footprint) stands at the bay mouth (50, 45) facing
  +y, then from t = 28 s reverses at 1.25 m/s down into the bay at (50, 5):
  it faces +y while it moves -y, and its reversing zone (6 m long, full
  width) lies behind its rear, ahead of the motion. Its centre crosses the
  walkway y = 20 at tc = 28 + 25 / 1.25 = 48 s. The crew (radius 0.5,
  buffer 0.5: r = 1) walks the walkway y = 20 from x = 10 to x = 90 at
  1 m/s from t = 0, so s = x - 10 and the lane is s = 40 +- 1.25. With
  V = 1.25, v = 1, k = r sqrt(V^2 + v^2) / (V v) = 1.280625: the body
  forbids the rounded rectangle |s - 40| < 2.25, |t - 48| < (4.5 + 1) /
  1.25; the zone the one centred at t = 48 - (4.5 + 3) / 1.25 = 42 s,
  |t - 42| < (3 + 1) / 1.25 (docs/spacetime.md, "Reversing"). The naive
  walk t = s passes below the body's region (its lowest t - s is 48 - 40 -
  3.6 - 1.25 - k = 1.869 s > 0) but through the zone's (lowest t - s: 48 -
  40 - 8.4 - 1.25 - k = -2.931 s < 0): one naive conflict, part
  reversing_zone. The worker cannot pass in front (it departs at 0 at full
  speed), so it waits for the body's upper-left corner arc: the MOVE line
  t = s + tau with tau = max (t - s) = 48 - 40 + 3.6 + 1.25 + k =
  14.130625 s. It arrives at 94.131 s after a 14.131 s wait, no residual
  conflict. Driven forwards, or without its zone, the same truck would let
  the crew walk straight through (0 conflicts, no wait). The bay's walls
  stand either side of the truck's track.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
  points: {bay-mouth: [50, 45], bay: [50, 5]}
  obstacles:
    - {id: bay-wall-west, rect: {min: [44, 0], max: [46, 12]}}
    - {id: bay-wall-east, rect: {min: [54, 0], max: [56, 12]}}
equipment:
  - id: delivery-truck
    footprint: {length: 9, width: 2.5}
    speed: 1.25
    route: [bay-mouth, {reverse: bay}]
    pattern: once
    start: 28
    reversing_zone: 6
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[10, 20], [90, 20]], depart: 0}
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
  trips.mean_wait: {approx: 14.130625, rel: 0.0001}
