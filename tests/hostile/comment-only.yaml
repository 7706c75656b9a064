# attack: a file of comments only (this very file)
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: the file holds no YAML document
