sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  walkways:
    - {id: path, polyline: [[0, 5], [50, 5]]}
