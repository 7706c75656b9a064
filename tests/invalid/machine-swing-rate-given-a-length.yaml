sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
machines:
  - id: exc
    excavator: {base: [20, 80], dig: 0, dump: 90, swing_rate: 30 m, tail_radius: 3, house_width: 3, reach: 9 ft, boom_width: 1}
# expect: 5:63: error: machines[0].excavator.swing_rate: expected a turning rate (a number in deg/s or with a unit: deg/s, rad/s), found a length '30 m'
