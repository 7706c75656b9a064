# attack: a 999 comment reading just "dxflib": libdxflib takes its version from the characters after "dxflib " and throws std::out_of_range on a shorter one
# args: validate {file}
# exit: 0
# message: ok (0 obstacles
sitesim: 1
site:
  dxf: dxf/dxflib-comment.dxf
  scale: 1
  layers: {boundary: SITE}
