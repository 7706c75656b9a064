sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule:
  import: schedule/summary.xml
  format: mspdi
  map:
    "22": {layout: {}}
# expect: 8:5: error: schedule.map.22: unknown activity '22': no activity of schedule/summary.xml has this id (did you mean '2'?)
