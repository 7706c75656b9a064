sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
name: "xô€€y"
# expect: 5:9: error: the file is not a YAML text file (binary or non-UTF-8 data here)
