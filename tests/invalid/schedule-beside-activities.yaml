sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
activities:
  - {id: a, duration: 1h}
schedule: {import: schedule/summary.xml, format: mspdi}
# expect: 6:11: error: schedule: the activities come from 'schedule' or from 'activities', not both
