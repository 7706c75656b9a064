# attack: a DXF cut off in the middle of an entity
# args: validate {file}
# exit: 2
# message: (truncated?)
sitesim: 1
site:
  dxf: dxf/truncated.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
