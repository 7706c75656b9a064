sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/duplicate-id.p6.xml, format: p6}
# expect: 4:20: error: schedule.import: schedule/duplicate-id.p6.xml: line 7: duplicate activity id 'A1000' (also at line 5)
