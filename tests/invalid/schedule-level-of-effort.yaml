sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 60], [0, 60]]
schedule: {import: schedule/level-of-effort.p6.xml, format: p6}
# expect: 4:20: error: schedule.import: schedule/level-of-effort.p6.xml: line 6: activity SUP is a 'Level of Effort' activity, whose dates follow other activities; sitesim imports tasks and milestones
