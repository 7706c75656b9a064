sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
resources:
  loader: {at: [20, 50], approach: [-1, 0], spacing: 6}
fleets:
  - {id: t, count: 2, radius: 2, speed: 5, start_at: [90, 50], breakdowns: {every: 8h, repair: 30min},
     cycle: [{travel: [[90, 50], [60, 50]]}, {use: loader, duration: 60}, {travel: [[20, 50], [20, 80], [90, 80], [90, 50]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 6:76: error: fleets[0].breakdowns: fleet 't' uses resource 'loader', which has a place ('at'): units that break down cannot queue in line (not supported)
