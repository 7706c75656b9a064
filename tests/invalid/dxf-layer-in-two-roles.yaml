sitesim: 1
site:
  dxf: dxf/plan.dxf
  layers: {boundary: SITE, obstacles: [OBST, PTS], points: pts}
# expect: 4:60: error: site.layers.points: layer 'pts' is listed twice (one role per layer)
