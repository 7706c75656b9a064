sitesim: 1
name: "Phases: a temporary fence, then open ground"
description: >
  Layout epochs. Activity fence-off (0 to 300 s) adds a fence across the
  site at its start and removes it at its finish; then works runs 300 to
  1000 s. The worker's trips west -> east every 100 s while the project runs
  (until 1000 s): departures 0, 100, ..., 900 = 10 trips. The three that
  depart while the fence stands (0, 100, 200) are unreachable; from 300 s
  the fence is gone and the other seven are reachable. Makespan 1000 s.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points:
    west: [20, 50]
    east: [80, 50]
  obstacles:
    - id: fence
      rect: {min: [48, 0], max: [52, 100]}
      initially: absent
workers:
  - id: crew
    radius: 0.5
    speed: 1.0
    trips:
      - {from: west, to: east, every: 100, start: 0, until: 1000}
activities:
  - id: fence-off
    duration: 300
    layout: {add: [fence]}
    on_finish: {remove: [fence]}
  - id: works
    after: [fence-off]
    duration: 700
run:
  seed: 1
  horizon: 1h
expect:
  makespan: 1000
  trips.count: 10
  trips.unreachable: 3
  conflicts.naive: 0
