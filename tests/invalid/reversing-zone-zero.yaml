sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - id: truck
    footprint: {length: 10, width: 3}
    speed: 1.8
    route: [A, {reverse: C}]
    reversing_zone: 0
# expect: 10:21: error: equipment[0].reversing_zone: must be positive (got 0)
