sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  obstacles:
    - {id: o, rect: {min: [1, 1], max: [2, 2]}, initialy: absent}
# expect: 5:49: error: site.obstacles[0].initialy: unknown key 'initialy' (did you mean 'initially'?)
