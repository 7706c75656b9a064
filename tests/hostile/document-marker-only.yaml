# attack: a lone '---' document marker
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: the file holds no YAML document
---
