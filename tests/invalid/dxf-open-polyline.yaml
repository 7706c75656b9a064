sitesim: 1
site:
  dxf: dxf/open-polyline.dxf
  layers: {boundary: SITE, obstacles: OBST}
# expect: 3:8: warning: site.dxf: dxf/open-polyline.dxf states no drawing units ($INSUNITS absent): its coordinates are taken as m; give site.scale to say so
# expect: 3:8: error: site.dxf: dxf/open-polyline.dxf: entity B7 (LWPOLYLINE on layer 'OBST', line 61) is an open polyline (an outline must be closed)
