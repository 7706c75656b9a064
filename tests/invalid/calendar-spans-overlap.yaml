sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours:
    mon: [07:00-12:00, 11:00-16:00]
activities:
  - {id: a, duration: 8h}
# expect: 8:10: error: calendar.hours.mon: spans overlap: 07:00-12:00 and 11:00-16:00
