# attack: a lognormal whose sd / mean overflows the engine's sigma computation
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: activities[0].duration.lognormal.mean: duration out of range
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: a, duration: {lognormal: {mean: 1e-13, sd: 1e12}}}
