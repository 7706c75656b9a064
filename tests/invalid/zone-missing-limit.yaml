sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  zones:
    - {id: gate, polygon: [[40, 0], [60, 0], [60, 30], [40, 30]]}
# expect: 5:7: error: site.zones[0].speed_limit: missing required key 'speed_limit'
