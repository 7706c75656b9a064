sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
calendar:
  hours: {mon: 07:00-16:00}
activities:
  - {id: a, duration: 8h}
# expect: 6:3: error: calendar.start: missing required key 'start'
