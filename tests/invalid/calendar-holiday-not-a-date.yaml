sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00}
  holidays: [2026-12-25, 2026-13-01]
activities:
  - {id: a, duration: 8h}
# expect: 8:26: error: calendar.holidays[1]: expected a date 'YYYY-MM-DD' (a real date), found '2026-13-01'
