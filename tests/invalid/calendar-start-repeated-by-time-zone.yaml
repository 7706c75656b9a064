sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-10-25 02:15
  time_zone: Europe/Berlin
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 6:10: error: calendar.start: the local time occurs twice in Europe/Berlin (the clocks repeat it as the offset changes) (got 2026-10-25 02:15); start at another time
