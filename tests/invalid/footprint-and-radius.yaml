sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - {id: truck, radius: 2, footprint: {length: 10, width: 3}, speed: 1.8, route: [A, C]}
# expect: 6:39: error: equipment[0].footprint: give exactly one of 'footprint' or 'radius'
