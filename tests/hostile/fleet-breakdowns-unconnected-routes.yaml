# attack: breakdowns so frequent that only the drives between two short, unconnected routes (1 km apart) exceed the limit; the estimate must count those drives
# args: validate {file}
# exit: 2
# message: breakdowns per replication
sitesim: 1
name: breakdowns on unconnected routes
site:
  boundary: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]
  points: {a: [1, 1], b: [2, 1], c: [998, 998], d: [999, 998]}
fleets:
  - id: trucks
    count: 1
    radius: 1
    speed: 1
    start_at: a
    cycle:
      - travel: [a, b]
      - travel: [c, d]
    breakdowns: {every: 0.002, repair: 0}
activities:
  - id: haul
    work: {fleet: trucks, cycles: 1000}
