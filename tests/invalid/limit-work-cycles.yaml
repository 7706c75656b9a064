sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10, 10], cycle: [{delay: 1}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 600000}}
  - {id: more, after: [haul], work: {fleet: t, cycles: 400001}}
# expect: 6:41: error: activities[0].work.cycles: the activities' work adds up to 1000001 fleet cycles per replication; at most 1000000 (every cycle's events and motion are held while the replication's trips are planned): model larger loads per cycle
