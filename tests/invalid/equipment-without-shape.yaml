sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - {id: truck, speed: 1.8, route: [A, C]}
# expect: 6:5: error: equipment[0].radius: missing required key 'radius'
