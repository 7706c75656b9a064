sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 22:00-06:00}
activities:
  - {id: a, duration: 8h}
# expect: 7:16: error: calendar.hours.mon: a span must end after it starts on the same day (got 22:00-06:00); a shift across midnight is two spans: one to 24:00, one from 00:00 the next day
