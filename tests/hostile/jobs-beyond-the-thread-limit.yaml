# attack: --jobs asks for a billion threads (and one beyond int): a usage error, not a failed thread creation or a wrapped count
# args: run {file} -o {out} --jobs 1000000000 --quiet
# args: sweep {file} --set workers.w.speed=1,2 -o {out} --jobs 4294967297 --quiet
# args: check {file} --jobs 257
# exit: 2
# message: --jobs must be at most 256
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 50], B: [90, 50]}
workers:
  - id: w
    radius: 0.5
    speed: 1
    trips:
      - {from: A, to: B, depart: 0}
run: {horizon: 10min, seed: 1}
