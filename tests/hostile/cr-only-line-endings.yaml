# attack: old Mac line endings (CR only): the whole file is one line
# setup: grep -v '^#' {file} | tr '\n' '\r' > {work}/s.yaml
# args: validate {work}/s.yaml
# exit: 2
# message: error: YAML syntax error
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
