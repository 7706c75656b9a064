# attack: /dev/zero as the scenario file (endless input); it is only read, and must stay a device
# args: validate /dev/zero
# args: run /dev/zero -o {out}
# args: sweep /dev/zero --set run.seed=1,2 -o {out}
# exit: 2
# message: /dev/zero: error: not a regular file
# timeout: 20
