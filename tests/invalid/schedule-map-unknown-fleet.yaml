sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule:
  import: schedule/summary.xml
  format: mspdi
  map:
    "2": {work: {fleet: trucks, cycles: 3}, duration: 1h}
# expect: 8:25: error: schedule.map.2.work.fleet: unknown fleet 'trucks' (none defined)
# expect: 8:45: error: schedule.map.2.duration: unknown key 'duration' (allowed: work, layout, on_finish, trips, work_at)
