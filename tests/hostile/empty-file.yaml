# attack: a file of zero bytes
# setup: : > {work}/s.yaml
# args: validate {work}/s.yaml
# args: run {work}/s.yaml -o {out}
# exit: 2
# message: error: the file is empty
