# attack: a boundary with a repeated consecutive point (a zero-length edge)
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: site.boundary: expected a simple polygon, but it has a repeated consecutive point at index 2
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 0], [100, 100], [0, 100]]
