sitesim: 1
name: Road widening, trucks queueing at the excavator and tipping off site
description: >
  A strip along an existing road is dug out. Traffic management sets out
  cones (20 min); three trucks (8 m x 2.5 m boxes, 5 m/s) then take 9 loads:
  each cycle is the drive in from the east gate to the line's end (240 m,
  48 s), loading at the excavator (4 min, in line east of it at 10 m
  spacing, moving up westwards), the drive off round the north lane back to
  the gate (410 m, 82 s) and the round trip to the tip off the site (25 min).
  Kerbing follows for 2 h, its forms over the dug strip.
  Hand calculation (deterministic): digging starts at 1200 s; the trucks
  reach the line's end together at 1248 s and stand at the excavator and 10
  and 20 m behind it at 1258 s. Loads: 1258-1498; the next truck waits until
  the leaver is a spacing away (2 s) and drives up (2 s): 1502-1742,
  1746-1986. A truck is back at the line's end 82 + 1500 + 48 = 1630 s after
  its load ends: in rounds 2 and 3 the first finds the line empty (10 s
  drive, load ends 3378 and 5258) and each next one arrives 6 s before the
  one ahead ends and loads 4 s after it: a round period of 1880 s. The 9th
  load ends at 1986 + 2 x 1880 = 5746 s, its cycle (drive off 82 s, tip
  1500 s) at 7328 s, the digging's finish; makespan 7328 + 7200 = 14528 s.
  Excavator held: per round 250 + 244 + 244 = 738 s, utilisation
  3 x 738 / 14528 = 0.1523954. Waits: round 1 0, 250, 494; rounds 2, 3 0, 6,
  6: total 768 s, mean 85.333 s, mean queue 768 / 14528 = 0.0528634. Truck
  utilisation: 9 x (48 + 240 + 82 + 1500) / (3 x 6128) = 0.9154700.
units: {length: m}
site:
  boundary: [[0, 0], [400, 0], [400, 40], [0, 40]]
  points:
    gate: [390, 10]
    line-end: [150, 10]
    dig-face: [100, 10]
    flag-station: [200, 36]
    works-van: [250, 36]
  obstacles:
    - id: cones
      rect: {min: [160, 15], max: [380, 17]}
      initially: absent
    - id: kerb-forms
      rect: {min: [70, 2], max: [160, 6]}
      initially: absent
resources:
  excavator:
    at: dig-face
    approach: [-1, 0]   # trucks move up westwards; the line lies east of the excavator
    spacing: 10
fleets:
  - id: trucks
    count: 3
    footprint: {length: 8, width: 2.5}
    speed: 5
    start_at: gate
    cycle:
      - travel: [gate, line-end]
      - use: excavator
        duration: 4min
      - travel: [dig-face, [60, 10], [60, 30], [390, 30], gate]
      - offsite: {duration: 25min}              # to the tip and back
workers:
  - id: flagger
    radius: 0.5
    speed: 1.0
    trips:
      - {from: works-van, to: flag-station, every: 1h, until: 4h}
activities:
  - id: traffic-management
    duration: 20min
    layout: {add: [cones]}
  - id: dig
    after: [traffic-management]
    work: {fleet: trucks, cycles: 9}
  - id: kerbing
    after: [dig]
    duration: 2h
    layout: {add: [kerb-forms]}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: {approx: 14528, rel: 1.0e-9}
  activities.dig.finish: {approx: 7328, rel: 1.0e-9}
  fleets.trucks.cycles: 9
  resources.excavator.utilization: {approx: 0.1523953744493392, rel: 1.0e-6}
  resources.excavator.mean_wait: {approx: 85.33333333333333, rel: 1.0e-6}
  resources.excavator.mean_queue: {approx: 0.05286343612334802, rel: 1.0e-6}
  fleets.trucks.utilization: {approx: 0.9154699738903395, rel: 1.0e-6}
  trips.count: 4
