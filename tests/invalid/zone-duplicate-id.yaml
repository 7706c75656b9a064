sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  zones:
    - {id: gate, polygon: [[40, 0], [60, 0], [60, 30], [40, 30]], speed_limit: 2}
    - {id: gate, polygon: [[0, 40], [30, 40], [30, 60], [0, 60]], speed_limit: 3}
# expect: 6:12: error: site.zones[1].id: duplicate zone id 'gate'
