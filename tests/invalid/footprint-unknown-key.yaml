sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - {id: truck, footprint: {length: 10, breadth: 3}, speed: 1.8, route: [A, C]}
# expect: 6:28: error: equipment[0].footprint.width: missing required key 'width'
# expect: 6:41: error: equipment[0].footprint.breadth: unknown key 'breadth' (allowed: length, width)
