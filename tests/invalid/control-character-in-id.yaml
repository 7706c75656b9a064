sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: "dig\e[2J", duration: 10}
# expect: 6:10: error: activities[0].id: an id must not contain control characters (found U+001B)
