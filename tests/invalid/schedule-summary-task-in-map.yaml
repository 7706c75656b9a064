sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule:
  import: schedule/summary.xml
  format: mspdi
  map:
    "1": {layout: {}}
# expect: 8:5: error: schedule.map.1: '1' is a summary task of schedule/summary.xml (line 4): it is not simulated; map the tasks below it
