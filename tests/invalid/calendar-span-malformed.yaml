sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 7-16}
activities:
  - {id: a, duration: 8h}
# expect: 7:16: error: calendar.hours.mon: expected a span 'HH:MM-HH:MM' (24:00 may end it), found '7-16'
