# attack: search: roadmap combined with the keys that rank candidate paths: each is refused at its key, never silently one or the other
# args: validate {file}
# exit: 2
# message: planning.alternatives: conflicts with search: roadmap
# message: planning.velocity: conflicts with search: roadmap
# message: planning.rank: conflicts with search: roadmap
sitesim: 2
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 90]}
planning:
  search: roadmap
  alternatives: 100
  velocity: paper
  rank: [exposure, clearance]
