sitesim: 3
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
# expect: 1:10: error: sitesim: unsupported format version 3 (this sitesim reads versions 1 and 2)
