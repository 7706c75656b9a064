sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - id: flagger
    radius: 0.5
    speed: 1
    work_at: {point: [10, 10], polygon: [[20, 20], [30, 20], [30, 30]]}
# expect: 7:14: error: workers[0].work_at: stationary work needs exactly one of 'point' or 'polygon'
