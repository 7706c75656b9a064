# GeoJSON outputs of `run` (geojson_writer.cpp) and the site's placement on
# the earth through PROJ (geo_projection.cpp).
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/geo_projection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/geojson_writer.cpp
)
list(APPEND SITESIM_APP_LIBS PROJ::proj)
