# The paper's case study (seed paper, section IV.A, Figure 3): the material
# supply worker walks the printed trajectory C -> D while the dump truck goes
# back and forth between A and B at 1.8 ft/s. Site block copied from
# scenarios/paper/site.yaml (reconstructed layout; obstacles do not matter for
# a given path). See docs/spacetime.md for what this reproduces.
sitesim: 1
name: Paper case study, truck radius 7.5
description: Material-supply worker on the paper's trajectory vs the dump truck A <-> B (truck radius 7.5).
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
    radius: 7.5
    speed: 1.8
    route: [A, B]
    pattern: back-and-forth
    start: 0

workers:
  - id: material-supply
    # Combined radius worker + truck + buffer = 0.5 + 7.5 + 0 (docs/spacetime.md):
    # 8 for the figure's reading, close to the 7.5 that the region's size implies.
    radius: 0.5
    speed: 2.0
    trips:
      - path: [[71, 42], [82.5, 42], [82.5, 55], [72.5, 63.34], [72.5, 115.88], [80, 121.06], [90, 124.5], [95, 124.5], [95, 115]]
        depart: 0

planning:
  velocity: exact
  safety_buffer: 0     # the paper uses none
  rank: [conflicts, length]

run:
  horizon: 1h
