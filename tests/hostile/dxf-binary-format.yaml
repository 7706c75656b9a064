# attack: a binary DXF (AutoCAD's other encoding), which the text reader would misread
# args: validate {file}
# exit: 2
# message: a binary DXF file; save the drawing as ASCII DXF
sitesim: 1
site:
  dxf: dxf/binary-dxf.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
