# attack: a fleet failing every 1e-9 s of operating time: 60 billion breakdowns per one-minute cycle
# args: validate {file}
# exit: 2
# message: fleets[0].breakdowns.every: the fleets' work would expect
# args: run {file} -o {out} --quiet
# exit: 2
# message: at most 1000000
# timeout: 30
# memory: 1024
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
fleets:
  - {id: t, count: 1000, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 1min}, {travel: [[10, 10], [90, 10]]}],
     breakdowns: {every: 1e-9, repair: 1e-9}}
activities:
  - {id: haul, work: {fleet: t, cycles: 1000000}}
