sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
activities:
  - {id: a, duration: 5 m}
# expect: 6:23: error: activities[0].duration: expected a duration (seconds or a string like '90s', '15min', '2h', '3d'), found a length '5 m'
