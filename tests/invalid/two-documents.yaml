sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
  obstacles:
    - {id: hut, rect: {min: [40, 40], max: [60, 60]}}
---
sitesim: 1
# expect: 7:1: error: the file holds 2 YAML documents; a scenario is one
