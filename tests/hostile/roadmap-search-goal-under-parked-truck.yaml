# attack: a goal under a truck parked for the whole run, among shuttling trucks: the roadmap search must end (no plan: unavoidable), not explore every safe interval of a 1 h window
# args: run {file} -o {out} --quiet
# exit: 0
# timeout: 60
sitesim: 2
site:
  boundary: [[0, 0], [200, 0], [200, 200], [0, 200]]
  points: {A: [10, 10], B: [190, 190]}
  obstacles:
    - {id: b1, rect: {min: [40, 40], max: [80, 80]}}
    - {id: b2, rect: {min: [120, 40], max: [160, 80]}}
    - {id: b3, rect: {min: [40, 120], max: [80, 160]}}
    - {id: b4, rect: {min: [120, 120], max: [160, 160]}}
equipment:
  - {id: parked, radius: 3, speed: 0.001, route: [B, [190, 189.5]]}
  - {id: t1, radius: 2, speed: 5, route: [[100, 5], [100, 195]], pattern: back-and-forth}
  - {id: t2, radius: 2, speed: 4, route: [[5, 100], [195, 100]], pattern: back-and-forth}
workers:
  - id: w
    radius: 0.5
    speed: 1.5
    trips: [{from: A, to: B, every: 10min, start: 0, until: 1h}]
run: {horizon: 2h}
