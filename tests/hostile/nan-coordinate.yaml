# attack: a NaN coordinate in the site boundary (NaN fails every comparison, so range checks pass it)
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: site.boundary[1][0]: expected a finite number, found '.nan'
sitesim: 1
site:
  boundary: [[0, 0], [.nan, 0], [100, 100], [0, 100]]
