# attack: NaN as a distribution parameter of an activity duration
# args: validate {file}
# args: run {file} -o {out}
# exit: 2
# message: activities[0].duration.normal.mean: expected a duration
# message: found '.nan'
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
activities:
  - id: dig
    duration: {normal: {mean: .nan, sd: 1}}
