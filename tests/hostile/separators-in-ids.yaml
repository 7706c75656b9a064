# attack: ids that break metric paths and --set KEY=V1,V2 ('.', ',', '=') or hide whitespace
# args: validate {file}
# args: run {file} -o {out} --quiet
# exit: 2
# message: resources.a.b: id 'a.b' must not contain '.'
# message: workers[0].id: id 'w,1' must not contain ','
# message: activities[0].id: id 'x=1' must not contain '='
# message: workers[1].id: id 'w ' must not start or end with whitespace
sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90], C: [50, 10]}
resources: {a.b: {capacity: 1}}
workers:
  - {id: "w,1", radius: 0.5, speed: 1}
  - {id: "w ", radius: 0.5, speed: 1}
activities:
  - {id: "x=1", duration: 10}
