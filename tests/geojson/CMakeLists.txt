# The GeoJSON outputs of `sitesim run`, read back by an independent reader:
# Python's json, shapely (geometry validity) and pyproj (Geod: the geodesic
# distance and azimuth from site.geo.origin), run with pytest.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, where python3-shapely and -pyproj are installed
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME geojson.outputs
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
          --basetemp=${PROJECT_BINARY_DIR}/test-scratch/geojson-pytest)
set_tests_properties(geojson.outputs PROPERTIES ENVIRONMENT "SITESIM=$<TARGET_FILE:sitesim>" TIMEOUT 600)
