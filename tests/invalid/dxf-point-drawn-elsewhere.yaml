sitesim: 1
site:
  dxf: dxf/plan.dxf
  layers: {boundary: SITE, obstacles: [OBST], points: PTS}
  points:
    gate: [6, 5]
# expect: 6:5: error: site.points.gate: point 'gate' is drawn (entity D4 (TEXT on layer 'PTS', line 111)) at another place
