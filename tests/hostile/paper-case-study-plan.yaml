# attack: the paper's trip planned alone under a 1 GiB address-space limit (a correct result: safe, waits 12.3 s)
# args: plan {dir}/../../scenarios/paper/case-study.yaml --json {out}
# exit: 0
# message: material-supply trip 0: safe, length 124.251447102165, arrive 74.4189338919168 (naive 62.1257235510826, 1 naive conflicts), wait 12.2932103408342
# memory: 1024
# timeout: 60
