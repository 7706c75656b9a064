# attack: 3000 random bytes named .dxf
# args: validate {file}
# exit: 2
# message: dxf/binary-junk.dxf: line 1: expected a group code
sitesim: 1
site:
  dxf: dxf/binary-junk.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
