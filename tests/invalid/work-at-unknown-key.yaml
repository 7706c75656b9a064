sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - {id: crew, radius: 0.5, speed: 1, work_at: {point: [10, 10], depart: 1h}}
# expect: 4:66: error: workers[0].work_at.depart: unknown key 'depart' (allowed: point, polygon, from, until, calendar)
