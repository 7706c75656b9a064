sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/cycle.xml, format: mspdi}
# expect: 4:20: error: schedule.import: schedule/cycle.xml: precedence cycle (each must finish before the next starts): 1 (line 4) -> 2 (line 6) -> 3 (line 8) -> 1 (line 4)
