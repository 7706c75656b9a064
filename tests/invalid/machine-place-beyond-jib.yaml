sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
resources: {loader: {capacity: 2}}
machines:
  - id: m
    crane: {mast: [50, 50], jib: 20, pick: [40, 50], place: [50, 80], slew_rate: 6, trolley_speed: 0.5, load: {radius: 1}, drop_radius: 4}
# expect: 7:61: error: machines[0].crane.place: the hook reaches from the mast out to the jib's length (20): got 30 from the mast
