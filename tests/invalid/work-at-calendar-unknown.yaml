sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00}
workers:
  - {id: watch, radius: 0.5, speed: 1, work_at: {point: [10, 10], until: 2d, calendar: nights}}
# expect: 7:88: error: workers[0].work_at.calendar: expected one of site, none, found 'nights'
