sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-02-30 07:00
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 6:10: error: calendar.start: expected a local date and time 'YYYY-MM-DD HH:MM' (a real date), found '2026-02-30 07:00'
