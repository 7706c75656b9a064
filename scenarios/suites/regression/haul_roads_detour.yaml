sitesim: 1
name: Haul roads, a detour round a pump set up on the direct lane
description: >
  One truck (radius 2, 10 m/s) hauls between the gate and the pit on the
  lanes of site.roads: the direct lane (280 m, 28 s), a one-way lane out
  round the north (60 + 280 + 60 = 400 m, 40 s) and a one-way lane back
  round the south (70 + 280 + 70 = 420 m, 42 s). A survey (130 s) comes
  before a pump that stands on the direct lane for 400 s (present over
  [130, 530]). Each travel step takes the shortest lane route open when it
  starts. Hand calculation (deterministic): cycle 1 out at 0 (direct, 28 s),
  60 s at the pit, back at 88 (direct, 116), 60 s at the gate: 176. Cycle 2:
  out at 176 with the pump there (north, 216), back at 276 (south, 318),
  378. Cycle 3: out at 378 (north, 418), back at 478 (south, 520), 580.
  Cycle 4: the pump gone at 530, out at 580 (direct, 608), back at 668
  (direct, 696), 756 = the haul's finish = makespan (the pump leaves at
  530). The truck is never idle in its cycles: utilisation 1. No truck is on
  the direct lane when the pump arrives (the last direct leg ends at 116).
units: {length: m}
site:
  boundary: [[0, 0], [300, 0], [300, 200], [0, 200]]
  obstacles:
    - {id: pump, rect: {min: [140, 95], max: [160, 105]}, initially: absent}
  roads:
    points:
      gate: [10, 100]
      pit: [290, 100]
      n1: [10, 160]
      n2: [290, 160]
      s1: [10, 30]
      s2: [290, 30]
    lanes:
      - [gate, pit]
      - {points: [gate, n1, n2, pit], one_way: true}
      - {points: [pit, s2, s1, gate], one_way: true}
fleets:
  - id: trucks
    count: 1
    radius: 2
    speed: 10
    start_at: gate
    cycle:
      - travel: [gate, pit]
      - delay: 60
      - travel: [pit, gate]
      - delay: 60
activities:
  - {id: haul, work: {fleet: trucks, cycles: 4}}
  - {id: survey, duration: 130}
  - id: pump-in
    after: [survey]
    duration: 400
    layout: {add: [pump]}
    on_finish: {remove: [pump]}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: {approx: 756, rel: 1.0e-9}
  activities.haul.finish: {approx: 756, rel: 1.0e-9}
  activities.pump-in.finish: {approx: 530, rel: 1.0e-9}
  fleets.trucks.cycles: 4
  fleets.trucks.utilization: {approx: 1, rel: 1.0e-9}
