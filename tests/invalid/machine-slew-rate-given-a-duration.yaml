sitesim: 1
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
machines:
  - id: crane
    crane: {mast: [50, 50], jib: 30, pick: [30, 50], place: [50, 70], slew_rate: 6 s, trolley_speed: 0.5,
            load: {radius: 1}, drop_radius: 3}
# expect: 5:82: error: machines[0].crane.slew_rate: expected a turning rate (a number in deg/s or with a unit: deg/s, rad/s), found a duration '6 s'
