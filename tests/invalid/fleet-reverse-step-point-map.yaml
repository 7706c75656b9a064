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
      - {travel: [pit, {reverse: dump}]}
# expect: 14:24: error: fleets[0].cycle[1].travel[1]: expected a point [x, y] or a name from site.points, found a map
