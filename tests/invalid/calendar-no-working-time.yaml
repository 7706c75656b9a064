sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 12:00-13:00, tue: off}
  breaks: [12:00-13:00]
activities:
  - {id: a, duration: 8h}
# expect: 7:10: error: calendar.hours: the calendar has no working time (every day is off or taken by the breaks)
