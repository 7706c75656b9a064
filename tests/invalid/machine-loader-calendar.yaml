sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
resources: {loader: {capacity: 1}}
machines:
  - id: m
    loader: loader
    calendar: none
    excavator: {base: [40, 20], dig: 0, dump: 90, swing_rate: 30, tail_radius: 3, house_width: 3, reach: 9, boom_width: 1}
# expect: 8:15: error: machines[0].calendar: a machine with 'loader' follows the calendar of the fleet it serves: no 'calendar'
