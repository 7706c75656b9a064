sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {pit: [10, 10], dump: [90, 10]}
resources: {loader: {capacity: 1}}
fleets:
  - id: trucks
    count: 2
    footprint: {width: 3}
    speed: 2
    start_at: pit
    cycle:
      - {use: loader, duration: 60}
      - {travel: [pit, dump]}
      - {delay: 30}
      - {travel: [dump, pit]}
# expect: 9:16: error: fleets[0].footprint.length: missing required key 'length'
