sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {"A,B": [10, 10]}
fleets:
  - {id: "x=y", count: 1, radius: 1, speed: 2, start_at: [5, 5], cycle: [{delay: 10}]}
# expect: 4:12: error: site.points.A,B: id 'A,B' must not contain ',' (ids must not contain '.', ';', ',', '=' or control characters)
# expect: 6:10: error: fleets[0].id: id 'x=y' must not contain '=' (ids must not contain '.', ';', ',', '=' or control characters)
