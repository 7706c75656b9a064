sitesim: 2
site: {boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]}
planning: {search: paths, off_walkway_factor: 2}
# expect: 3:47: error: planning.off_walkway_factor: needs search: roadmap (the walkway preference is a cost of the roadmap search)
