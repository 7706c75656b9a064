# attack: a coordinate beyond the 1e12 magnitude limit
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: number out of range (magnitude must not exceed 1e12): '1e13'
sitesim: 1
site:
  boundary: [[0, 0], [1e13, 0], [100, 100], [0, 100]]
