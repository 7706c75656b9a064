# attack: a scenario file that does not exist
# args: validate {work}/nope.yaml
# args: run {work}/nope.yaml -o {out}
# exit: 2
# message: nope.yaml: error: no such file
