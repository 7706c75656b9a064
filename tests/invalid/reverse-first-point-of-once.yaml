sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - id: truck
    footprint: {length: 10, width: 3}
    speed: 1.8
    route: [{reverse: A}, C]
# expect: 9:13: error: equipment[0].route[0]: no leg arrives at the first point of a route that is not a loop: nothing to drive backwards
