# attack: a self-intersecting (bow-tie) boundary
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: site.boundary: expected a simple polygon, but it is self-intersecting: edge 0 crosses edge 2
sitesim: 1
site:
  boundary: [[0, 0], [100, 100], [100, 0], [0, 100]]
