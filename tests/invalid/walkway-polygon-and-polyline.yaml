sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  walkways:
    - {id: path, polygon: [[0, 0], [10, 0], [10, 10]], polyline: [[0, 5], [50, 5]], width: 2}
# expect: 5:7: error: site.walkways[0]: a walkway needs exactly one of 'polygon' or 'polyline' (with 'width')
