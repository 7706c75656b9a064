# attack: raising run.max_trips beyond its own ceiling
# args: validate {file}
# exit: 2
# message: run.max_trips: must be at most 10000000 (got 1000000000)
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
run: {max_trips: 1000000000}
