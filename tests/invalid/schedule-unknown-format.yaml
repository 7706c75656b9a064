sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/summary.xml, format: msproject}
# expect: 4:50: error: schedule.format: expected one of mspdi, p6, found 'msproject'
