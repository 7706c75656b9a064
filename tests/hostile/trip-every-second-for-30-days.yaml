# attack: a trip every 1 s over a 30-day horizon: 2.6 million trips (2.7 GB before)
# args: validate {file}
# exit: 2
# message: this scenario has up to 2592000 trips per replication
# args: run {file} -o {out} --quiet
# exit: 2
# message: raise run.max_trips (at most 10000000) if you mean it
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [10,10], to: [90,90], every: 1s}]}
run: {horizon: 30d}
