sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
resources:
  loader: {at: [20, 50], approach: [-1, 0], spacing: 30 s}
fleets:
  - {id: t, count: 3, footprint: {length: 6, width: 2}, speed: 5, start_at: [90, 50],
     cycle: [{travel: [[90, 50], [60, 50]]}, {use: loader, duration: 60}, {travel: [[20, 50], [20, 80], [90, 80], [90, 50]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 4:54: error: resources.loader.spacing: expected a length (a number in m or with a unit: m, ft), found a duration '30 s'
