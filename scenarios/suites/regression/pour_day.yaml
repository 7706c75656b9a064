sitesim: 1
name: Pour day, mixers queueing at the pump
description: >
  A slab pour. A concrete pump is set up north of the pump bay (30 min, its
  outriggers an obstacle); four truck mixers (9.5 m x 2.5 m boxes, 5 m/s on
  site) bring 12 loads from the batching plant: each cycle is the round trip
  to the plant (off the site: 40 min), the drive in from the gate to the end
  of the lane (90 m, 18 s), discharge at the pump (12 min, in line behind the
  bay at 12 m spacing, moving up westwards) and the drive off the bay round
  the site back to the gate (290 m, 58 s). Packing up the pump takes 30 min.
  Hand calculation (deterministic): the pour starts at 1800 s; all four
  mixers are back at 4200 s and at the lane end at 4218 s, where they join
  the line together: the first drives 60 m to the bay (12 s), the others to
  places 1..3 (x = 52, 64, 76), each arriving with the one ahead, at 4230 s.
  Discharges: 4230-4950; then each next mixer waits until the leaver is a
  spacing away (12 / 5 = 2.4 s) and drives up 12 m (2.4 s): 4954.8-5674.8,
  5679.6-6399.6, 6404.4-7124.4. A mixer is back at the lane end 58 + 2400 +
  18 = 2476 s after its discharge ends, so in rounds 2 and 3 the first finds
  the line empty (12 s drive, discharge ends 7438 + 720 = 8158, then 11366)
  and each next one arrives 7.2 s before the one ahead ends and discharges
  4.8 s after it: a round period of 3208 s. The 12th discharge ends at
  7124.4 + 2 x 3208 = 13540.4 s, its drive to the gate at 13598.4 s (the
  pour's finish); makespan 13598.4 + 1800 = 15398.4 s.
  Pump held (grant to release): per round 732 + 3 x 724.8 = 2906.4 s,
  utilisation 3 x 2906.4 / 15398.4 = 0.5662406. Waits (join to grant):
  round 1 0, 732, 1456.8, 2181.6; rounds 2, 3 0, 7.2, 7.2, 7.2: total 4413.6 s,
  mean 367.8 s, mean queue 4413.6 / 15398.4 = 0.2866272. Mixer utilisation
  (busy = away, travel, discharge; not in line): 12 x 3196 / (4 x 11798.4)
  = 0.8126526.
units: {length: m}
site:
  boundary: [[0, 0], [200, 0], [200, 120], [0, 120]]
  points:
    gate: [190, 20]
    lane-end: [100, 20]
    pump-bay: [40, 20]
    office: [150, 100]
    pump-operator: [70, 50]
  obstacles:
    - id: slab
      rect: {min: [10, 70], max: [120, 110]}
    - id: pump-truck
      rect: {min: [20, 28], max: [55, 45]}
      initially: absent
resources:
  pump:
    at: pump-bay
    approach: [-1, 0]   # mixers move up westwards; the line lies east of the bay
    spacing: 12
fleets:
  - id: mixers
    count: 4
    footprint: {length: 9.5, width: 2.5}
    speed: 5
    start_at: gate
    cycle:
      - offsite: {duration: 40min}              # to the batching plant and back
      - travel: [gate, lane-end]
      - use: pump
        duration: 12min
      - travel: [pump-bay, [10, 20], [10, 60], [190, 60], gate]
workers:
  - id: pump-crew
    radius: 0.5
    speed: 1.2
    trips:
      - {from: office, to: pump-operator, every: 30min, until: 4h}
activities:
  - id: pump-setup
    duration: 30min
    layout: {add: [pump-truck]}
  - id: pour
    after: [pump-setup]
    work: {fleet: mixers, cycles: 12}
  - id: pack-up
    after: [pour]
    duration: 30min
    on_finish: {remove: [pump-truck]}
run:
  seed: 1
  horizon: 1d
expect:
  makespan: {approx: 15398.4, rel: 1.0e-9}
  activities.pour.finish: {approx: 13598.4, rel: 1.0e-9}
  fleets.mixers.cycles: 12
  resources.pump.utilization: {approx: 0.5662406483790524, rel: 1.0e-6}
  resources.pump.mean_wait: {approx: 367.8, rel: 1.0e-6}
  resources.pump.mean_queue: {approx: 0.2866271820448878, rel: 1.0e-6}
  fleets.mixers.utilization: {approx: 0.8126525630593979, rel: 1.0e-6}
  trips.count: 8
