# attack: a site 1e8 across with the sample spacing the limit's message suggests: must plan, within memory
# args: run {file} -o {out} --quiet
# exit: 0
# timeout: 120
sitesim: 1
site: {boundary: [[0,0],[1e8,0],[1e8,1e8],[0,1e8]]}
workers:
  - {id: w, radius: 0.5, speed: 1.5, trips: [{from: [10,10], to: [9e7,9e7], depart: 0}]}
planning: {sample_spacing: 1601}
