# attack: one INSERT with a 30000 x 30000 column/row array: 9e8 copies of a block
# args: validate {file}
# exit: 2
# message: explode into more than 1000000 vertices, labels and block copies
sitesim: 1
site:
  dxf: dxf/block-array-30000-by-30000.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
