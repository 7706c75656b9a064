# attack: a bulge of 1e11: an almost full circle of radius 2.5e8 through two points 0.001 apart
# args: validate {file}
# exit: 2
# message: dxf/near-infinite-bulge.dxf: entity B2 (LWPOLYLINE on layer 'OBST', line 61): obstacle 'B2' is not inside the site boundary
sitesim: 1
site:
  dxf: dxf/near-infinite-bulge.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
