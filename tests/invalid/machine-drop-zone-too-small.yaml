sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
resources: {loader: {capacity: 2}}
machines:
  - id: m
    crane: {mast: [50, 50], jib: 40, pick: [20, 50], place: [50, 80], slew_rate: 6, trolley_speed: 0.5, load: {length: 6, width: 2}, drop_radius: 2}
# expect: 7:147: error: machines[0].crane.drop_radius: the drop zone must cover the load: at least 3.16228 (got 2)
