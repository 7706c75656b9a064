sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: "a¿Øb", duration: 10}
# expect: 6:12: error: the file is not a YAML text file (binary or non-UTF-8 data here)
