sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {pit: [10, 10], dump: [90, 10]}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    footprint: {length: 8, width: 3}
    speed: 2
    start_at: pit
    cycle:
      - {use: loader, duration: 60}
      - {travel: [pit, dump], reverse: [dump, pit]}
# expect: 14:9: error: fleets[0].cycle[1]: a cycle step has exactly one of 'use', 'travel', 'reverse', 'delay' or 'offsite'
