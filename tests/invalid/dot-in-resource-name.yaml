sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
resources: {load.er: {capacity: 1}}
# expect: 5:13: error: resources.load.er: id 'load.er' must not contain '.' (ids must not contain '.', ';', ',', '=' or control characters)
