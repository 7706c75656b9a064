sitesim: 1
name: A tower crane lifting over a walkway during a pour
description: >
  The crane (mast (50, 50)) lifts a 4 m x 2 m skip from pick (20, 50) to
  place (50, 80), both 30 m out: the jib slews 90 deg clockwise at 6 deg/s
  (15 s) with no trolleying, after a 30 s hook-on; it unhooks for 30 s and
  returns empty in 15 s (period 90 s, from t = 0). The load and its drop
  zone (radius 4) exist during the lifted travels only, t in [30, 45] mod 90.
  The load passes 135 deg, the point (28.79, 71.21), at t = 37.5 s. The
  walkway runs along y = 71.21 from x = 10 to x = 50. Worker radius 0.5,
  safety buffer 0 (stated below). Trip 1 (finisher-a) walks it at 1 m/s from t = 18.71 s and is
  at x = 28.79 at t = 37.5 s, under the load's centre: its naive walk
  conflicts with the load and with the drop zone (separation 0), so its
  STOP/MOVE plan along the walkway waits (at least until the load has
  passed: the load is gone from the walkway's neighbourhood by t = 45 s, so
  the plan arrives by 45 + 40 - 18.79 = 66.2 s at the latest, a wait of at
  most 66.2 - 58.71 = 7.5 s). Trip 2 (finisher-b) walks it from t = 46 s
  to t = 86 s, while the hook is empty (t in [45, 120)): no conflict, no
  wait. Trip 3 (runner) is planned on the roadmap from t = 18.71 s: its
  executed plan has no conflict.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
machines:
  - id: tower-crane
    start: 0
    until: 2h
    crane: {mast: [50, 50], jib: 40, pick: [20, 50], place: [50, 80], slew_rate: 6, trolley_speed: 0.5,
            dwell_pick: 30s, dwell_place: 30s, load: {length: 4, width: 2}, drop_radius: 4}
workers:
  - id: finisher-a
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[10, 71.21], [50, 71.21]], depart: 18.71}
  - id: finisher-b
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[10, 71.21], [50, 71.21]], depart: 46}
  - id: runner
    radius: 0.5
    speed: 1.0
    trips:
      - {from: [10, 71.21], to: [50, 71.21], depart: 18.71}
planning:
  velocity: exact
  safety_buffer: 0
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 3
  trips.unreachable: 0
  conflicts.naive: 2
  conflicts.residual: 0
  workers.finisher-a.total_wait: {min: 0.1, max: 7.5}
  workers.finisher-b.conflicts: 0
  workers.finisher-b.total_wait: 0
  workers.runner.conflicts: 0
