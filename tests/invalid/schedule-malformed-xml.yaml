sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/malformed.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/malformed.xml: line 7, column 1: malformed XML: Premature end of data in tag Project line 2
