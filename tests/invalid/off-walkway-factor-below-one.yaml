sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
planning: {off_walkway_factor: 0.5}
