sitesim: 1
site:
  dxf: dxf/no-such-plan.dxf
  layers: {boundary: SITE}
# expect: 3:8: error: site.dxf: dxf/no-such-plan.dxf: no such file
