sitesim: 1
name: Multi-phase building project
description: >
  A four-phase project (site preparation, excavation, foundations, structure)
  over about five weeks of working days. The site works 07:00-17:00 Monday to
  Friday with a lunch break 12:00-13:00 (9 working hours a day) from Monday
  2 March 2026; durations and truck cycles progress in working time only,
  the lag before the structure (the foundations' concrete curing) runs
  around the clock. Each phase changes the site layout: the excavation
  opens a pit and a spoil pile, the foundations bring a rebar yard, the
  structure replaces the pit by the building's footprint. Dump trucks queue
  in line west of the excavator at the pit's south edge and haul the spoil
  off the site through the gate to a tip; concrete mixers come from the
  batching plant through the gate and queue in line for the pump at the pour
  point; both return to their parks in the south-west corner, where they
  stand when they are not working. The crews walk between the site office
  and their work; during the excavation a banksman stands by the gate,
  beside the trucks' way out, in working hours.
units: {length: m}

calendar:
  start: 2026-03-02 07:00          # a Monday
  hours: {mon: 07:00-17:00, tue: 07:00-17:00, wed: 07:00-17:00, thu: 07:00-17:00, fri: 07:00-17:00}
  breaks: [12:00-13:00]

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
  - id: banksman
    radius: 0.5
    speed: 1.0

activities:
  - id: site-prep
    duration: 18h                  # two working days: Monday and Tuesday
    trips:
      - {worker: crew, from: office-door, to: work-face, every: 1h}
  - id: excavation
    after: [site-prep]
    work: {fleet: dump-trucks, cycles: 150}
    layout: {add: [pit, spoil-pile]}
    trips:
      - {worker: crew, from: office-door, to: yard-door, every: 30min}
    # 3.6 m from the trucks' last leg to the gate ([40, 75] -> gate): a truck
    # passing comes within r_worker + r_truck + safety_buffer = 4 m.
    work_at:
      - {worker: banksman, point: [10, 58]}
  - id: foundations
    after: [excavation]
    work: {fleet: mixers, cycles: 60}
    layout: {add: [rebar-yard]}
    on_finish: {remove: [spoil-pile]}
    trips:
      - {worker: crew, from: office-door, to: yard-door, every: 30min}
  - id: structure
    after: [{id: foundations, lag: 2d}]
    duration: {triangular: {min: 90h, mode: 108h, max: 135h}}   # 10 to 15 working days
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
  horizon: 120d

# Hand-checked. The calendar: site-prep's 18 working hours are Monday
# 07:00-17:00 less lunch (9 h) and Tuesday's 9 h, so it ends Tuesday 17:00,
# 34 h after the start; the excavation starts at the next working instant,
# Wednesday 07:00 (48 h). The banksman: each of the 150 truck cycles passes
# it once on the straight leg [40, 75] -> gate at d = 155 / sqrt(1850) =
# 3.60368 m (the leg's closest point is 8.7 m from the gate, inside it), so
# 150 conflicts, each lasting 2 sqrt(R^2 - d^2) / v = 0.694379 s with
# R = 0.5 + 2.5 + 1 = 4 m and v = 5 m/s: 104.157 s of exposure. The
# excavation runs from Wednesday 07:00 to Thursday afternoon, so the
# banksman stands for 4 working spans (two mornings, two afternoons).
expect:
  activities.site-prep.finish: 122400
  activities.excavation.start: 172800
  workers.banksman.conflicts: 150
  workers.banksman.min_separation: {approx: 3.603677, rel: 1.0e-6}
  workers.banksman.exposure: {approx: 104.156846, rel: 1.0e-6}
  workers.banksman.stations: 4
