sitesim: 1
site:
  boundary: [[0, 0], [10, 0], [10, 10]]
  layers: {boundary: SITE}
  scale: 0.001
# expect: 4:11: error: site.layers: 'layers' belongs to a drawn site; it needs 'dxf'
# expect: 5:10: error: site.scale: 'scale' belongs to a drawn site; it needs 'dxf'
