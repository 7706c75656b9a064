sitesim: 1
site:
  dxf: dxf/plan.dxf
  layers: {boundary: SITE, obstacles: [OBSTACLES], points: PTS}
# expect: 4:40: error: site.layers.obstacles[0]: layer 'OBSTACLES' is not in dxf/plan.dxf (its layers: SITE, OBST, PTS)
