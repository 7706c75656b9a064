# attack: Windows line endings (CRLF) throughout; the scenario is valid (a correct result)
# setup: sed 's/$/\r/' {file} > {work}/s.yaml
# args: validate {work}/s.yaml
# exit: 0
# message: ok (0 obstacles, 0 equipment, 0 fleets, 1 workers, 0 activities)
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
