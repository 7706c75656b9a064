sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{from: [10, 10], to: [90, 90], every: 1s}]}
run: {horizon: 30d}
# expect: 4:82: error: workers[0].trips[0].every: this scenario has up to 2592000 trips per replication (this trip 2592000: every 1 s from 0 s until the horizon 2592000 s); the limit is run.max_trips = 1000000 (the default): raise run.max_trips (at most 10000000) if you mean it, or give recurring trips a longer 'every' or an 'until'
