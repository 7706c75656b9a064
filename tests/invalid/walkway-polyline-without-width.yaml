sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  walkways:
    - {id: path, polyline: [[0, 5], [50, 5]]}
# expect: 5:7: error: site.walkways[0].width: missing required key 'width'
