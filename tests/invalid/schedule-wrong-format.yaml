sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/summary.xml, format: p6}
# expect: 4:20: error: schedule.import: schedule/summary.xml: line 2: the root element is <Project>, not P6's <APIBusinessObjects> (format: p6)
