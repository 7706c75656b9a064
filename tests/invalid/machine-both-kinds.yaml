sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
resources: {loader: {capacity: 2}}
machines:
  - id: m
    excavator: {base: [40, 20], dig: 0, dump: 90, swing_rate: 30, tail_radius: 3, house_width: 3, reach: 9, boom_width: 1}
    crane: {mast: [50, 50], jib: 40, pick: [20, 50], place: [50, 80], slew_rate: 6, trolley_speed: 0.5, load: {radius: 1}, drop_radius: 4}
# expect: 6:5: error: machines[0]: give exactly one of 'excavator' or 'crane'
