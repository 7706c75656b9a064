# attack: 1e400 overflows a double to inf while parsing
# args: validate {file}
# args: run {file} -o {out}
# args: plan {file} --json {out}
# exit: 2
# message: run.horizon: number out of range: '1e400'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
run: {horizon: 1e400}
