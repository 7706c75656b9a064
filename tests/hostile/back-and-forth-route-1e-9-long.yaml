# attack: a back-and-forth route 1e-9 long: a pass every 1e-9 s over the whole horizon
# args: validate {file}
# exit: 2
# message: legs of a loop or back-and-forth route must be at least 0.0001
# args: run {file} -o {out} --quiet
# exit: 2
# message: equipment[0].route: leg 0 of a repeating route is
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [[50,50],[50.000000001,50]], pattern: back-and-forth}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [10,10], to: [90,90], depart: 0}]}
