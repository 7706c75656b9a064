# attack: an overlong UTF-8 encoding of '/' in an activity id (C0 AF); run failed with a json exception
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: 11:12: error: the file is not a YAML text file (binary or non-UTF-8 data here)
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: "a¿Øb", duration: 10}
