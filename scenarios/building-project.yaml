sitesim: 1
name: Multi-phase building project
description: >
  A four-phase project (site preparation, excavation, foundations, structure)
  over about three weeks. Each phase changes the site layout: the excavation
  opens a pit and a spoil pile, the foundations bring a rebar yard, the
  structure replaces the pit by the building's footprint. Dump trucks queue
  in line west of the excavator at the pit's south edge and haul the spoil
  off the site through the gate to a tip; concrete mixers come from the
  batching plant through the gate and queue in line for the pump at the pour
  point; both return to their parks in the south-west corner, where they
  stand when they are not working. The crews walk between the site office
  and their work.
units: {length: m}

site:
  boundary: [[0, 0], [160, 0], [160, 100], [0, 100]]
  points:
    gate: [5, 50]
    truck-park: [12, 10]
    mixer-park: [25, 10]
    office-door: [22, 88]
    pit-edge: [70, 30]
    pour-point: [70, 28]
    spoil-tip: [130, 80]
    yard-door: [125, 22]
    work-face: [95, 50]
  obstacles:
    - id: site-office
      rect: {min: [10, 90], max: [35, 98]}
    - id: pit
      rect: {min: [55, 35], max: [90, 65]}
      initially: absent
    - id: spoil-pile
      polygon: [[120, 84], [145, 84], [150, 95], [115, 95]]
      initially: absent
    - id: rebar-yard
      rect: {min: [115, 8], max: [140, 20]}
      initially: absent
    - id: building
      rect: {min: [55, 35], max: [90, 65]}
      initially: absent

resources:
  # Trucks (radius 2.5) stand 7 m apart west of pit-edge and move up eastwards.
  excavator: {at: pit-edge, approach: [1, 0], spacing: 7}
  # Mixers (radius 2) stand 5 m apart west of pour-point.
  pump: {at: pour-point, approach: [1, 0], spacing: 5}

fleets:
  - id: dump-trucks
    count: 5
    radius: 2.5
    speed: 5.0
    start_at: truck-park
    cycle:
      - travel: [truck-park, [30, 25], [35, 30]]           # to the end of the excavator's line
      - use: excavator
        duration: {triangular: {min: 90, mode: 120, max: 180}}
      - travel: [pit-edge, [100, 25], [100, 75], [40, 75], gate]  # east off the place, round the pit
      - offsite: {duration: {triangular: {min: 20min, mode: 25min, max: 40min}}}  # to the tip and back
      - travel: [gate, truck-park]
  - id: mixers
    count: 2
    radius: 2.0
    speed: 4.0
    start_at: mixer-park
    cycle:
      - travel: [mixer-park, [20, 40], gate]
      - offsite: {duration: {uniform: {min: 30min, max: 45min}}}   # to the batching plant and back
      - travel: [gate, [40, 25], [55, 28]]                 # to the end of the pump's line
      - use: pump
        duration: {uniform: {min: 10min, max: 15min}}
      - travel: [pour-point, [100, 25], [100, 75], [40, 75], [20, 40], mixer-park]

workers:
  - id: crew
    radius: 0.5
    speed: 1.2
  - id: supply
    radius: 0.5
    speed: 1.0
    trips:
      - {from: gate, to: office-door, every: 2h, start: 1h}

activities:
  - id: site-prep
    duration: 1d
    trips:
      - {worker: crew, from: office-door, to: work-face, every: 1h}
  - id: excavation
    after: [site-prep]
    work: {fleet: dump-trucks, cycles: 150}
    layout: {add: [pit, spoil-pile]}
    trips:
      - {worker: crew, from: office-door, to: yard-door, every: 30min}
  - id: foundations
    after: [excavation]
    work: {fleet: mixers, cycles: 60}
    layout: {add: [rebar-yard]}
    on_finish: {remove: [spoil-pile]}
    trips:
      - {worker: crew, from: office-door, to: yard-door, every: 30min}
  - id: structure
    after: [{id: foundations, lag: 2d}]
    duration: {triangular: {min: 7d, mode: 9d, max: 12d}}
    layout: {add: [building], remove: [pit]}
    trips:
      - {worker: crew, from: yard-door, to: work-face, every: 1h}

planning:
  sample_spacing: 2.0
  margin: 0.5
  alternatives: 1
  velocity: exact
  safety_buffer: 1.0

run:
  seed: 7
  replications: 1
  horizon: 60d
