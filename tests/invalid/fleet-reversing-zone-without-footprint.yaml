sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {pit: [10, 10], dump: [90, 10]}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    radius: 2.5
    speed: 2
    start_at: pit
    reversing_zone: 4
    cycle:
      - {use: loader, duration: 60}
      - {travel: [pit, dump]}
      - {reverse: [dump, pit]}
# expect: 12:21: error: fleets[0].reversing_zone: a reversing zone needs a box 'footprint' (a disk has no rear)
