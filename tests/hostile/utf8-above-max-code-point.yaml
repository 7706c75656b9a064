# attack: a 4-byte UTF-8 sequence above U+10FFFF in a worker id
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: the file is not a YAML text file (binary or non-UTF-8 data here)
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
workers:
  - {id: "wô€€", radius: 0.5, speed: 1}
