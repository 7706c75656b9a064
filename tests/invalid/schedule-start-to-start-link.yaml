sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/start-to-start.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/start-to-start.xml: line 6: task UID 2: the link from UID 1 is start-to-start (SS, Type 3); sitesim's precedence is finish-to-start (FS, Type 1) only
