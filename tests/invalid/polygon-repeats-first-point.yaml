sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - id: shed
      polygon:
        - [10, 10]
        - [20, 10]
        - [20, 20]
        - [10, 10]
# expect: 10:11: error: site.obstacles[0].polygon[3]: the last point repeats the first: a polygon is closed automatically, so drop it
