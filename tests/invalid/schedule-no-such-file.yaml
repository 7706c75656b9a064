sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/plan.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/plan.xml: no such file
