# attack: a site boundary whose points all lie on one line
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: site.boundary: expected a simple polygon, but it folds back on itself
sitesim: 1
site:
  boundary: [[0, 0], [50, 0], [100, 0]]
