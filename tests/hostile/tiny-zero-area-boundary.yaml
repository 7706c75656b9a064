# attack: a triangle of side 1e-300 whose area underflows to zero (refused by the lower bound on nonzero numbers)
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: number out of range (a nonzero magnitude must be at least 1e-12
sitesim: 1
site:
  boundary: [[0, 0], [1e-300, 0], [0, 1e-300]]
