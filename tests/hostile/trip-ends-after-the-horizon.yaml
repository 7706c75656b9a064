# attack: a trip that ends after run.horizon while the truck crosses its path after it (reported "0 conflicts" before)
# args: run {file} -o {out}
# exit: 0
# message: warning: 1 trip(s) end after the run's horizon (20 s)
# message: trips.csv reason past_horizon
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
equipment:
  - {id: truck, radius: 2, speed: 1, route: [[50,95],[50,5]]}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{path: [[5,50],[95,50]], depart: 0}]}
run: {horizon: 20}
