# attack: --replications 10000000 on the command line, above the documented maximum (22 GB before)
# args: run {file} -o {out} --quiet --replications 10000000
# exit: 2
# message: --replications must be at most 100000 (got 10000000)
# args: sweep {file} --set run.seed=1..2 -o {out} --quiet --replications 10000000
# exit: 2
# message: --replications must be at most 100000 (got 10000000)
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{path: [[50,10],[50,90]], depart: 0}]}
run: {seed: 42}
