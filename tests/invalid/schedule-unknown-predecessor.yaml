sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/unknown-predecessor.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/unknown-predecessor.xml: line 6: task UID 2: the link names PredecessorUID 9, which is no task of the file
