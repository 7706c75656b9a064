# attack: a plain string at the root
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: error: expected a scenario map starting with 'sitesim: 1', found 'hello'
hello
