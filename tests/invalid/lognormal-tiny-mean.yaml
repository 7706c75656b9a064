sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: a, duration: {lognormal: {mean: 1e-160, sd: 1}}}
# expect: 6:42: error: activities[0].duration.lognormal.mean: duration out of range (a nonzero duration must be at least 1e-12 s; write 0 for zero): '1e-160'
