sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {monday: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 7:11: error: calendar.hours.monday: unknown key 'monday' (allowed: mon, tue, wed, thu, fri, sat, sun)
