# site.dxf through the CLI on drawings written by ezdxf (Debian python3-ezdxf),
# run with pytest (python3-pytest); DXF files written by hand are in
# tests/activities/dxf_site_test.cpp, tests/invalid/dxf/ and tests/hostile/dxf/.
sitesim_add_pytest(dxf.site_import TIMEOUT 300)
