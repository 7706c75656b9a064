sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h, calendar: never}
# expect: 9:37: error: activities[0].calendar: expected one of site, none, found 'never'
