sitesim: 1
name: Long thin site (a road widening, 8:1)
description: >
  A 400 m by 50 m strip: a haul road along it, a worker crossing it between
  the compound on the south edge and the stockpile on the north edge.
units: {length: m}
site:
  boundary: [[0, 0], [400, 0], [400, 50], [0, 50]]
  points:
    west: [10, 25]
    east: [390, 25]
    compound: [200, 6]
    stockpile: [200, 44]
    far-end: [380, 8]
  obstacles:
    - {id: cabin, rect: {min: [185, 1], max: [198, 4]}}
    - {id: pile, polygon: [[240, 42], [280, 42], [270, 49], [250, 49]]}
    - {id: barrier, rect: {min: [100, 30], max: [140, 32]}}
equipment:
  - {id: roller, radius: 2, speed: 2, route: [west, east], pattern: back-and-forth}
workers:
  - id: road-widening-crew-north-section-with-a-long-id
    radius: 0.5
    speed: 1.2
    trips:
      - {from: compound, to: stockpile, every: 5min, start: 0, until: 1h}
      - {from: compound, to: far-end, every: 20min, start: 2min, until: 1h}
activities:
  - {id: widen, duration: 1h}
run: {seed: 1, replications: 1, horizon: 2h}
