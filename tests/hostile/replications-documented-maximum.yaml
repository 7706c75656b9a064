# attack: the documented maximum of 100000 replications (more than 3 GB before): streamed, a few tens of MB
# args: run {file} -o {out} --quiet --jobs 2
# exit: 0
# timeout: 300
# memory: 512
sitesim: 1
site: {boundary: [[0,0],[100,0],[100,100],[0,100]]}
equipment:
  - {id: truck, radius: 2, speed: 2, route: [[10,20],[90,20]], pattern: back-and-forth}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{path: [[50,10],[50,90]], depart: 0}]}
activities:
  - {id: dig, duration: {uniform: {min: 50, max: 70}}}
run: {replications: 100000, horizon: 1h}
