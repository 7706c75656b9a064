# attack: a list at the root instead of a map
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: expected a scenario map starting with 'sitesim: 1', found a list of 2
- sitesim: 1
- site: {boundary: [[0, 0], [1, 0], [1, 1]]}
