sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [[50, 50], [50.000000001, 50]], pattern: back-and-forth}
# expect: 4:45: error: equipment[0].route: leg 0 of a repeating route is 9.99997e-10 long; legs of a loop or back-and-forth route must be at least 0.0001 (1e-6 of the site's extent 100, the roadmap's resolution): merge the points or use pattern: once
