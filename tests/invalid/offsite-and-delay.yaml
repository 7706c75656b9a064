sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
fleets:
  - {id: t, count: 1, radius: 2, speed: 5, start_at: [90, 50], cycle: [{offsite: {duration: 1h}, delay: 30}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 4:72: error: fleets[0].cycle[0]: a cycle step has exactly one of 'use', 'travel', 'reverse', 'delay' or 'offsite'
