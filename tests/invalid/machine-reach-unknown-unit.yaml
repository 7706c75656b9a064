sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
machines:
  - id: exc
    excavator: {base: [20, 80], dig: 0, dump: 90, swing_rate: 30, tail_radius: 3, house_width: 3, reach: 9 yd, boom_width: 1}
# expect: 5:106: error: machines[0].excavator.reach: expected a length (a number in m or with a unit: m, ft), found '9 yd' (unknown unit 'yd')
