sitesim: 1
site:
  dxf: dxf/plan.dxf
  layers: {boundary: SITE}
  scale: -2
# expect: 5:10: error: site.scale: must be positive (got -2)
