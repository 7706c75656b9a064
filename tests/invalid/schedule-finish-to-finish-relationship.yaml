sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/finish-to-finish.p6.xml, format: p6}
# expect: 4:20: error: schedule.import: schedule/finish-to-finish.p6.xml: line 7: relationship 5 (A1000 -> A1010) is 'Finish to Finish'; sitesim's precedence is 'Finish to Start' only
