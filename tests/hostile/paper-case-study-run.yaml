# attack: the canonical paper case study, run whole under a 1 GiB address-space limit (a correct result)
# args: run {dir}/../../scenarios/paper/case-study.yaml -o {out}
# exit: 0
# message: Paper case study, truck radius 7.5 (1 replication, seed 42)
# message: trips.total_wait                   12.2932
# memory: 1024
# timeout: 60
