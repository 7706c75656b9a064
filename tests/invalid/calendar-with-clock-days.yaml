sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00}
schedule: {import: ../schedule/plan.mspdi.xml, format: mspdi, clock: days}
# expect: 7:70: error: schedule.clock: 'clock: days' folds working time into days, which the top-level 'calendar' already models; use 'clock: working' with a calendar
