sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - {id: w, radius: 0.5, speed: 250, trips: [{from: [10, 10], to: [90, 90]}]}
# expect: 4:33: error: workers[0].speed: must be at most 100 length units per second (got 250); no site vehicle or worker is faster (100 m/s is 360 km/h), so this is most likely a unit slip
