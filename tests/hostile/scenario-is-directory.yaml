# attack: a directory as the scenario file
# args: validate {dir}
# args: run {dir} -o {out}
# exit: 2
# message: error: not a regular file
