# attack: an LWPOLYLINE announcing 2e9 vertices: libdxflib allocates 64 GB for them up front
# args: validate {file}
# exit: 2
# message: count '2000000000' (group code 90) is not a whole number from 0 to 1000000
sitesim: 1
site:
  dxf: dxf/vertex-count-2e9.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
