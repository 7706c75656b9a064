sitesim: 1
units: {length: furlong}
site:
  dxf: dxf/millimetres.dxf
  layers: {boundary: SITE}
# expect: 2:17: error: units.length: unsupported length unit 'furlong': units.length is m or ft (plain numbers are in it); convert the file's lengths and speeds to one of them, or write each with its unit
