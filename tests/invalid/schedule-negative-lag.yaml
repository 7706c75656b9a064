sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/negative-lag.p6.xml, format: p6}
# expect: 4:20: error: schedule.import: schedule/negative-lag.p6.xml: line 7: relationship 5: Lag must be a number of hours from 0 to 2.7e8, found '-2' (sitesim has no negative lags, leads)
