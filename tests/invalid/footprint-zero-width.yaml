sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - {id: truck, footprint: {length: 10, width: 0}, speed: 1.8, route: [A, C]}
# expect: 6:48: error: equipment[0].footprint.width: must be positive (got 0)
