# attack: a triangle of side 1e-300 whose area underflows to zero
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: site.boundary: expected a simple polygon, but it has zero area
sitesim: 1
site:
  boundary: [[0, 0], [1e-300, 0], [0, 1e-300]]
