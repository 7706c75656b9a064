sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
resources: {loader: {capacity: 2}}
machines:
  - id: m
    excavator: {base: [40, 20], dig: 0, dump: 90, swing_rate: 30, tail_radius: 3, house_width: 3, reach: 9, boom_width: 1, speed: 2}
# expect: 7:124: error: machines[0].excavator.speed: unknown key 'speed' (allowed: base, dig, dump, swing_rate, dwell_dig, dwell_dump, tail_radius, house_width, reach, boom_width)
