# The paper's case study (seed paper, section IV.A): a 140 x 140 ft site with
# five static obstacles. The paper gives no coordinates for the obstacles; this
# layout is reconstructed (docs/roadmap.md) so that the shortest GVD path from
# C to D runs along the printed trajectory
#   (71,42) (82.5,42) (82.5,55) (72.5,63.34) (72.5,115.88) (80,121.06) (90,124.5) (95,124.5) (95,115):
# x = 72.5 is the mid-line between Building #1 (east wall x = 65) and
# Building #2 (west wall x = 80); y = 124.5 is the mid-line between the
# buildings' roofs (y = 109) and the site boundary (y = 140); x = 82.5 is the
# mid-line between the Office (east wall x = 75) and Material Storage (west
# wall x = 90). The dump truck's route A -> B passes between them.
sitesim: 1
name: Paper case study (excavation, material supply)
description: Reconstructed site of the seed paper, section IV.A.
units: {length: ft}

site:
  boundary: [[0, 0], [140, 0], [140, 140], [0, 140]]
  points:
    A: [50, 40]
    B: [100, 65]
    C: [71, 42]
    D: [95, 115]
    F: [20, 125]
    G: [125, 10]
  obstacles:
    - id: building-1
      rect: {min: [30, 60], max: [65, 109]}
    - id: building-2
      rect: {min: [80, 70], max: [130, 109]}
    - id: material-storage
      rect: {min: [90, 20], max: [120, 55]}
    - id: fabrication-area
      rect: {min: [10, 10], max: [40, 35]}
    - id: office
      rect: {min: [67, 42.5], max: [75, 48]}

equipment:
  - id: dump-truck
    radius: 7.5        # the paper's "radius 15" read as a diameter (docs/spacetime.md)
    speed: 1.8
    route: [A, B]
    pattern: back-and-forth

workers:
  - id: material-supply
    radius: 0.5        # a person's half-width; with margin 0.5 edges need clearance >= 1
    speed: 2.0
    trips:
      - {from: C, to: D, depart: 0}

planning:
  sample_spacing: 2.0
  margin: 0.5
  alternatives: 5
