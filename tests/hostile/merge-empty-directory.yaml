# attack: merging a directory that holds no records, and one that does not exist
# setup: mkdir -p {work}/shard/runs
# args: merge {work}/shard -o {out}
# exit: 2
# message: no run files (run-*.json) found
# args: merge {work}/nothing -o {out}
# exit: 2
# message: nothing: not a directory
