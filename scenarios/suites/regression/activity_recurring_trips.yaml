sitesim: 1
name: Recurring trips that exist while an activity runs
description: >
  site-prep 0 to 30 min; excavate 30 min to 90 min with a trip every 15 min
  from its start: offsets 0, 900, 1800, 2700 s (3600 s is the activity's
  finish, not before it) = 4 trips; plus one one-off worker trip at t = 0:
  5 trips. No equipment: no conflicts and no waiting. Makespan 5400 s.
units: {length: m}
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points:
    office: [10, 10]
    store: [90, 90]
workers:
  - id: crew
    radius: 0.5
    speed: 1.2
    trips:
      - {from: office, to: store, depart: 0}
activities:
  - id: site-prep
    duration: 30min
  - id: excavate
    after: [site-prep]
    duration: 1h
    trips:
      - {worker: crew, from: store, to: office, every: 15min}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: 5400
  activities.excavate.start: 1800
  trips.count: 5
  trips.unreachable: 0
  conflicts.naive: 0
  trips.total_wait: 0
