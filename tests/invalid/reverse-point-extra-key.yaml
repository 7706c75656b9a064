sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - id: truck
    footprint: {length: 10, width: 3}
    speed: 1.8
    route: [A, {reverse: C, dwell: 5}]
# expect: 9:16: error: equipment[0].route[1]: a route point is [x, y], a name from site.points, or {reverse: POINT}
