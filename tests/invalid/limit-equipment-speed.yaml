sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
equipment:
  - {id: truck, radius: 2, speed: 1e5, route: [[10, 50], [90, 50]]}
# expect: 4:35: error: equipment[0].speed: must be at most 100 length units per second (got 100000); no site vehicle or worker is faster (100 m/s is 360 km/h), so this is most likely a unit slip
