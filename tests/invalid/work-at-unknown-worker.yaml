sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - {id: flagger, radius: 0.5, speed: 1}
activities:
  - id: pour
    duration: 2h
    work_at: [{worker: flager, point: [10, 10]}]
# expect: 8:24: error: activities[0].work_at[0].worker: unknown worker 'flager' (did you mean 'flagger'?)
