sitesim: 1
site:
  points: {A: [1, 1]}
# expect: 3:3: error: site.boundary: missing required key 'boundary'
