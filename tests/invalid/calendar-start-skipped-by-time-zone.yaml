sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-29 02:30
  time_zone: Europe/Berlin
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 6:10: error: calendar.start: the local time does not exist in Europe/Berlin (the clocks skip it as the offset changes) (got 2026-03-29 02:30); start at another time
