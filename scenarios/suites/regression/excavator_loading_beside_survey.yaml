sitesim: 1
name: An excavator loading a truck fleet beside a survey crew
description: >
  The excavator (base (40, 20)) is the truck's loader: while the truck holds
  the loader for its 60 s service it swings one cycle per bucket, back to
  back, 4 whole cycles of 15 s (dig 180 deg -> dump 90 deg at 30 deg/s: 3 s,
  dwell 3 s, 3 s back, dwell 6 s) from t = 0. Worker radius 0.5 + buffer
  0.5: r = 1. The boom (reach 9, width 1.2) sweeps the upper-left quadrant,
  the tail (3 m x 3 m behind the base, corner 3.35 m out) the lower-right.
  Trip 1, survey-line, walks x = 45.5 from y = 8 to y = 26: the tail's
  nearest reach is x = 43 (at dig), 2.5 m > r, and the boom never turns
  below 90 deg: no conflict, although a disk of the swing's reach (9.08 m)
  would cover the line. Trip 2, staff-line, walks y = 25 from x = 25 to 55
  at 1 m/s from t = 0: at t = 8 s (x = 33, offset (-7, 5): 144.5 deg, 8.6 m
  out) the boom swinging back is at 150 deg, the worker 8.6 sin(5.5 deg) -
  0.6 = 0.23 m < r from it, and near t = 7.8 s the boom passes over the
  worker's centre (offset 8.8 m < reach): its naive walk has a conflict
  with separation 0 (conflicts.csv). Its STOP/MOVE plan waits until the
  loading ends: the 4th cycle's swing back ends at 54 s, and on y = 25 the
  boom's reach (corner 9.02 m out, + r) begins at x = 40 - sqrt(10.02^2 -
  5^2) = 31.3, 6.3 s from the start: a wait near 54 - 6.3 = 47.7 s (a little
  less: the boom is already past the worker's angle near the swing's end).
  Trip 3, chainman, is planned from (25, 25) to (55, 25) on the roadmap
  (the same straight line): the same naive conflict and wait. Two naive
  conflicts in all, none in the executed plans.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 50], [0, 50]]
  points:
    load: [40, 32]
    dump: [90, 32]
resources:
  loader: {capacity: 1}
fleets:
  - id: trucks
    count: 1
    radius: 1.5
    speed: 5.0
    start_at: load
    cycle:
      - use: loader
        duration: 60
      - travel: [load, dump]
      - delay: 30
      - travel: [dump, load]
activities:
  - id: haul
    work: {fleet: trucks, cycles: 3}
machines:
  - id: excavator
    loader: loader
    excavator: {base: [40, 20], dig: 180, dump: 90, swing_rate: 30, dwell_dig: 6, dwell_dump: 3,
                tail_radius: 3, house_width: 3, reach: 9, boom_width: 1.2}
workers:
  - id: survey-line
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[45.5, 8], [45.5, 26]], depart: 0}
  - id: staff-line
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[25, 25], [55, 25]], depart: 0}
  - id: chainman
    radius: 0.5
    speed: 1.0
    trips:
      - {from: [25, 25], to: [55, 25], depart: 0}
planning:
  velocity: exact
  safety_buffer: 0.5
run:
  seed: 1
  horizon: 1h
expect:
  trips.count: 3
  trips.unreachable: 0
  workers.survey-line.conflicts: 0
  conflicts.naive: 2
  conflicts.residual: 0
  workers.staff-line.conflicts: 0
  workers.staff-line.total_wait: {min: 44, max: 48}
  workers.chainman.conflicts: 0
  fleets.trucks.cycles: 3
