# attack: a Latin-1 byte (0xE9) in the scenario's name instead of UTF-8
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: :7:10: error: the file is not a YAML text file (binary or non-UTF-8 data here)
sitesim: 1
name: Café site
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
