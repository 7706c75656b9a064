# attack: merging a directory that holds no records
# setup: mkdir -p {work}/shard/runs
# args: merge {work}/shard -o {out}
# args: merge {work}/nothing -o {out}
# exit: 2
# message: error:
