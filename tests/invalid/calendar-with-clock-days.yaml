sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
calendar:
  start: 2026-03-02 07:00
  hours: {mon: 07:00-16:00}
schedule: {import: ../schedule/plan.mspdi.xml, format: mspdi, clock: days}
