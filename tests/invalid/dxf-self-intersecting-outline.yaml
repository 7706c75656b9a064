sitesim: 1
site:
  dxf: dxf/bow-tie.dxf
  layers: {boundary: SITE, obstacles: [OBST]}
# expect: 3:8: warning: site.dxf: dxf/bow-tie.dxf states no drawing units ($INSUNITS absent): its coordinates are taken as m; give site.scale to say so
# expect: 3:8: error: site.dxf: dxf/bow-tie.dxf: entity B8 (LWPOLYLINE on layer 'OBST', line 61) is not a simple polygon: it is self-intersecting: edge 0 crosses edge 2
