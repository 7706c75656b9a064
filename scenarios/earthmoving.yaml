sitesim: 1
name: Earthmoving with a loader and a truck fleet
description: >
  One loader fills a fleet of dump trucks at the pit; the trucks haul to the
  dump through the gate. The haul road crosses the walkway that the material
  supply crew uses between the site office and the material storage.
units: {length: m}

site:
  boundary: [[0, 0], [200, 0], [200, 120], [0, 120]]
  points:
    pit: [30, 90]
    gate: [100, 60]
    dump: [170, 30]
    office-door: [100, 16]
    storage-door: [100, 104]
  obstacles:
    - id: site-office
      rect: {min: [85, 2], max: [115, 14]}
    - id: material-storage
      rect: {min: [85, 106], max: [115, 118]}
    - id: excavation-pit-edge
      polygon: [[5, 100], [20, 100], [20, 115], [5, 115]]
    - id: spoil-pile
      rect: {min: [150, 80], max: [175, 100]}
      initially: absent

resources:
  loader: {capacity: 1}

fleets:
  - id: trucks
    count: 4
    radius: 2.5
    speed: 6.0
    start_at: pit
    cycle:
      - use: loader
        duration: {exponential: {mean: 2min}}
      - travel: [pit, gate, dump]
      - delay: {triangular: {min: 40, mode: 60, max: 90}}
      - travel: [dump, gate, pit]

workers:
  - id: material-supply
    radius: 0.5
    speed: 1.2
    trips:
      - {from: office-door, to: storage-door, every: 10min, start: 0, until: 4h}

activities:
  - id: site-prep
    duration: 30min
  - id: excavate
    after: [site-prep]
    work: {fleet: trucks, cycles: 40}
    layout: {add: [spoil-pile]}
  - id: backfill
    after: [{id: excavate, lag: 15min}]
    duration: {triangular: {min: 1h, mode: 90min, max: 2h}}

planning:
  sample_spacing: 2.0
  margin: 0.5
  alternatives: 3
  velocity: exact
  safety_buffer: 1.0

run:
  seed: 42
  replications: 1
  horizon: 2d
