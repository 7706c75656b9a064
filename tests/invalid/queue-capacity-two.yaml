sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
resources:
  loader: {capacity: 2, at: [20, 50], approach: [-1, 0], spacing: 6}
fleets:
  - {id: t, count: 3, radius: 2, speed: 5, start_at: [90, 50],
     cycle: [{travel: [[90, 50], [60, 50]]}, {use: loader, duration: 60}, {travel: [[20, 50], [20, 80], [90, 80], [90, 50]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 4:22: error: resources.loader.capacity: a resource with a place ('at') serves one unit at a time: capacity must be 1
