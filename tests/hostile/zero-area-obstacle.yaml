# attack: a collinear obstacle polygon and a rectangle of zero width
# args: validate {file}
# args: run {file} -o {out}
# args: roadmap {file} --json {out}
# exit: 2
# message: expected a simple polygon, but it folds back on itself
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: line, polygon: [[10, 10], [20, 20], [30, 30]]}
    - {id: flat, rect: {min: [40, 40], max: [40, 60]}}
