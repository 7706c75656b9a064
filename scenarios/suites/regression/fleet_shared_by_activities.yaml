sitesim: 1
name: One fleet shared by two activities in turn
description: >
  One truck, fixed cycle: load 10 s, 20 s out (200 m at 10 m/s), 0 s dump,
  20 s back = 50 s. Two work activities want the fleet from t = 0; a fleet
  works for one activity at a time, in file order. excavate: 4 cycles, 0 to
  200 s; haul-spoil then gets the truck at 200 s and runs 2 cycles to 300 s.
  Hand calculation: makespan 300 s, haul-spoil.start 200 s, 6 cycles in all,
  the loader busy 6 x 10 = 60 s of 300: utilisation 0.2.
units: {length: m}
site:
  boundary: [[0, 0], [300, 0], [300, 40], [0, 40]]
  points:
    pit: [20, 20]
    dump: [220, 20]
resources:
  loader: {capacity: 1}
fleets:
  - id: trucks
    count: 1
    radius: 2.0
    speed: 10.0
    start_at: pit
    cycle:
      - use: loader
        duration: 10
      - travel: [pit, dump]
      - travel: [dump, pit]
activities:
  - id: excavate
    work: {fleet: trucks, cycles: 4}
  - id: haul-spoil
    work: {fleet: trucks, cycles: 2}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: 300
  activities.excavate.finish: 200
  activities.haul-spoil.start: 200
  activities.haul-spoil.finish: 300
  fleets.trucks.cycles: 6
  resources.loader.utilization: {approx: 0.2, rel: 1.0e-6}
