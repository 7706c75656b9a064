sitesim: 1
units: {length: furlong}
site:
  dxf: dxf/millimetres.dxf
  layers: {boundary: SITE}
