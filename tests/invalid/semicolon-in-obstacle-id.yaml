sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: "hut;shed", rect: {min: [40, 40], max: [60, 60]}}
# expect: 6:12: error: site.obstacles[0].id: id 'hut;shed' must not contain ';' (ids must not contain '.', ';', ',', '=' or control characters)
