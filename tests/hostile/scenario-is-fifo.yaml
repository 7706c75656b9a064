# attack: a FIFO as the scenario file (reading it would block forever); the FIFO must stay a FIFO
# setup: mkfifo {work}/s.yaml
# args: validate {work}/s.yaml
# args: run {work}/s.yaml -o {out}
# args: plan {work}/s.yaml --json {out}
# exit: 2
# message: s.yaml: error: not a regular file
# timeout: 20
