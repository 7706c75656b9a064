# attack: a SPLINE (on a listed layer) announcing 2e9 knots: libdxflib allocates them up front
# args: validate {file}
# exit: 2
# message: count '2000000000' (group code 72)
sitesim: 1
site:
  dxf: dxf/spline-knots-2e9.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
