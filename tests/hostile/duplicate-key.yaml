# attack: a key given twice (a later value silently overriding the first)
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: sitesim: duplicate key 'sitesim'
sitesim: 1
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
