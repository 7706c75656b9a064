sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], C: [50, 10]}
equipment:
  - id: truck
    radius: 2
    speed: 1.8
    route: [A, {reverse: C}]
    reversing_zone: 5
# expect: 10:21: error: equipment[0].reversing_zone: a reversing zone needs a box 'footprint' (a disk has no rear)
