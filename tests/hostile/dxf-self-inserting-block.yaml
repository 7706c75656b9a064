# attack: a block that inserts itself: exploding it never ends
# args: validate {file}
# exit: 2
# message: blocks nest more than 16 levels deep (block 'LOOP' inserts itself?)
sitesim: 1
site:
  dxf: dxf/self-inserting-block.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
