sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: truck, radius: 2, speed: 90, route: [[10, 50], [50, 50]], pattern: back-and-forth}
# expect: 4:5: error: equipment[0]: one cycle of the repeating route takes 0.888889 s (length 80 at speed 90); a loop or back-and-forth route must take at least 1 s per cycle, or a trip's window would hold a knot for every pass: lower the speed or lengthen the route
# expect: 4:35: warning: equipment[0].speed: 90 m/s is faster than site equipment drives (more than 40 m/s); speeds are in length units per second, so check the unit (7 km/h is 1.944 m/s)
