# attack: raw ESC and BEL bytes (terminal escape sequence) in a name
# args: validate {file}
# exit: 2
# message: :6:8: error: the file is not a YAML text file (binary or non-UTF-8 data here)
sitesim: 1
name: a[2Jb
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
