# attack: a site drawn 1e300 wide: coordinates far beyond what the geometry can hold
# args: validate {file}
# exit: 2
# message: has a coordinate beyond 1e12
sitesim: 1
site:
  dxf: dxf/huge-coordinates.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
