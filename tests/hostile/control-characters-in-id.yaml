# attack: a YAML escape puts ESC (a terminal control sequence) into an activity id
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: activities[0].id: an id must not contain control characters (found U+001B)
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
activities:
  - {id: "dig\e]0;pwned\a", duration: 10}
