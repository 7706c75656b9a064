# attack: two YAML documents in one file (the second could override the first)
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: the file holds 2 YAML documents; a scenario is one
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
---
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
