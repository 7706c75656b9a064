# attack: a 300-byte file whose truck drives back and forth over 80 m at 1e5 m/s for 10 min (6 GB of knots before)
# args: validate {file}
# exit: 2
# message: equipment[0].speed: must be at most 100 length units per second (got 100000)
# args: run {file} -o {out} --quiet
# exit: 2
# message: a loop or back-and-forth route must take at least 1 s per cycle
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
equipment:
  - {id: truck, radius: 2, speed: 1e5, route: [[10,50],[90,50]], pattern: back-and-forth, until: 10min}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [50,10], to: [50,90], depart: 0}]}
run: {horizon: 10min}
