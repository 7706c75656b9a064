sitesim: 1
site:
  dxf: dxf/plan.dxf
  layers: {boundary: SITE, obstacles: [OBST], points: PTS}
  obstacles:
    - {id: hut, rect: {min: [1, 1], max: [2, 2]}, initially: absent}
# expect: 6:23: error: site.obstacles[0].rect: obstacle 'hut' is drawn (entity C3 (TEXT on layer 'OBST', line 97)); its entry here may only add attributes ('initially'), not a shape
