sitesim: 1
site:
  dxf: dxf/truncated.dxf
  layers: {boundary: SITE}
# expect: 3:8: error: site.dxf: dxf/truncated.dxf: the file ends at line 86 without its closing '0 / EOF' group (truncated?)
