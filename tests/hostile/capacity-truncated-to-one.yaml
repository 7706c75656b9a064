# attack: a resource capacity of 2^32 + 1, which was truncated to capacity 1 and ran silently
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: resources.loader.capacity: must be at most 2147483647 (got 4294967297)
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
resources: {loader: {capacity: 4294967297}}
fleets:
  - {id: t, count: 2, radius: 1, speed: 2, start_at: A, cycle: [{use: loader, duration: 10}, {travel: [A, B]}]}
activities:
  - {id: dig, work: {fleet: t, cycles: 3}}
run: {horizon: 1h}
