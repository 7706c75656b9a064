# attack: a UTF-8 encoded surrogate (U+D800) in the scenario name
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: 10:9: error: the file is not a YAML text file (binary or non-UTF-8 data here)
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
name: "xí €y"
