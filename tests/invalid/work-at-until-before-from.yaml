sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - id: flagger
    radius: 0.5
    speed: 1
    work_at: [{point: [10, 10], from: 2h, until: 1h}]
# expect: 7:50: error: workers[0].work_at[0].until: must be after 'from' (got until 3600 s, from 7200 s)
