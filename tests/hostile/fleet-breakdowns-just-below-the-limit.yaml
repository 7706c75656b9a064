# attack: the most breakdowns the limit lets through (about 900 000 expected, with exponential draws) must finish in bounded time and memory
# args: run {file} -o {out} --quiet --no-report
# exit: 0
# timeout: 60
# memory: 2048
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
fleets:
  - {id: t, count: 4, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 90}],
     breakdowns: {every: {exponential: {mean: 1}}, repair: {exponential: {mean: 1e-3}}}}
activities:
  - {id: haul, work: {fleet: t, cycles: 10000}}
