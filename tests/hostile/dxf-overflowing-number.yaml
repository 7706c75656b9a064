# attack: a coordinate 1e999 that overflows a double (libdxflib would read whatever the stream left)
# args: validate {file}
# exit: 2
# message: expected a finite number for group code 10, found '1e999'
sitesim: 1
site:
  dxf: dxf/overflowing-number.dxf
  scale: 1
  layers: {boundary: SITE, obstacles: [OBST]}
