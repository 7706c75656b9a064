sitesim: 1
site:
  dxf: dxf/plan.dxf
  boundary: [[0, 0], [10, 0], [10, 10]]
  layers: {boundary: SITE}
# expect: 4:13: error: site.boundary: the boundary comes from site.dxf (layers.boundary); give one or the other
