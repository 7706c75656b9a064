# attack: 40 blocks each inserting the next
# args: validate {file}
# exit: 2
# message: blocks nest more than 16 levels deep
sitesim: 1
site:
  dxf: dxf/deep-block-nesting.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
