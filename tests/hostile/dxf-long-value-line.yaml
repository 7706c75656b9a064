# attack: a 5000-character text value: libdxflib reads lines into a 1024-byte buffer
# args: validate {file}
# exit: 2
# message: a value longer than 1023 characters
sitesim: 1
site:
  dxf: dxf/long-value-line.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
