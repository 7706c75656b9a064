sitesim: 1
units: {length: furlong}
site:
  dxf: dxf/millimetres.dxf
  layers: {boundary: SITE}
# expect: 4:8: error: site.dxf: dxf/millimetres.dxf is drawn in mm ($INSUNITS 4), which cannot be converted to the scenario's length unit 'furlong'; give site.scale (scenario units per drawing unit)
