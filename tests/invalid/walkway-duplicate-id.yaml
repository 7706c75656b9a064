sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  walkways:
    - {id: path, polyline: [[0, 5], [50, 5]], width: 2}
    - {id: path, polyline: [[0, 50], [50, 50]], width: 2}
# expect: 6:12: error: site.walkways[1].id: duplicate walkway id 'path'
