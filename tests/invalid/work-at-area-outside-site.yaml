sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - id: crew
    radius: 0.5
    speed: 1
    work_at: {polygon: [[90, 90], [110, 90], [110, 110], [90, 110]]}
# expect: 7:24: error: workers[0].work_at.polygon: the work area is not inside the site boundary
