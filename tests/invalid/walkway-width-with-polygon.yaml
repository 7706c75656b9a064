sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  walkways:
    - {id: path, polygon: [[0, 0], [10, 0], [10, 10]], width: 2}
# expect: 5:63: error: site.walkways[0].width: 'width' goes with 'polyline', not with 'polygon'
