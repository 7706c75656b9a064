# attack: a lognormal delay whose mean squared underflows: every sample is NaN and the engine aborted
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: fleets[0].cycle[1].delay.lognormal.mean: duration out of range
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
resources: {loader: {capacity: 1}}
fleets:
  - {id: t, count: 2, radius: 1, speed: 2, start_at: A, cycle: [{use: loader, duration: 10}, {delay: {lognormal: {mean: 1e-160, sd: 1}}}, {travel: [A, B]}]}
activities:
  - {id: dig, work: {fleet: t, cycles: 3}}
run: {horizon: 1h}
