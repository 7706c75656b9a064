# attack: a file of blanks, tabs and newlines
# setup: printf '  \n\n \t \n' > {work}/s.yaml
# args: validate {work}/s.yaml
# args: run {work}/s.yaml -o {out}
# exit: 2
# message: error: the file is empty
