# attack: a fleet doing a billion 0.2 ms cycles over a 1 mm route (bad_alloc after 3.6 s, 1.1 GB, before)
# args: validate {file}
# exit: 2
# message: activities[0].work.cycles: the activities' work adds up to 1000000000 fleet cycles per replication; at most 1000000
# args: run {file} -o {out} --quiet
# exit: 2
# message: model larger loads per cycle
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
fleets:
  - {id: t, count: 1, radius: 1, speed: 10, start_at: [10,10], cycle: [{travel: [[10,10],[10.001,10]]}, {travel: [[10.001,10],[10,10]]}]}
activities:
  - {id: haul, work: {fleet: t, cycles: 1000000000}}
