# attack: a boundary of four copies of one point
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: site.boundary: expected a simple polygon, but it needs at least 3 distinct points (got 1)
sitesim: 1
site:
  boundary: [[0, 0], [0, 0], [0, 0], [0, 0]]
