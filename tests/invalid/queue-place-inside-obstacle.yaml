sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: hut, rect: {min: [48, 33], max: [52, 37]}}
resources:
  loader: {at: [20, 50], approach: [[50, 50], [50, 20]], spacing: 5}
fleets:
  - {id: t, count: 12, radius: 2, speed: 5, start_at: [90, 50],
     cycle: [{travel: [[90, 50], [60, 50]]}, {use: loader, duration: 60}, {travel: [[20, 50], [20, 80], [90, 80], [90, 50]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 10}}
# expect: 7:36: error: resources.loader.approach: the queue line crosses obstacle 'hut' between queue places 8 and 9
# expect: 7:36: error: resources.loader.approach: the queue line crosses obstacle 'hut' between queue places 9 and 10
# expect: 7:36: error: resources.loader.approach: queue place 9 (50, 35) lies inside obstacle 'hut'
