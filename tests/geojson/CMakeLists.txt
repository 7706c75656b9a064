# The GeoJSON outputs of `sitesim run`, read back by an independent reader:
# Python's json, shapely (geometry validity) and pyproj (Geod: the geodesic
# distance and azimuth from site.geo.origin), run with pytest.
sitesim_add_pytest(geojson.outputs TIMEOUT 600)
