# report.html writer. The renderer is a small static library so that
# tests/apps links the very same code; its CSS/JS stay real files under
# report_assets/ and are embedded at build time into a generated .cpp.
set(_report_dir ${CMAKE_CURRENT_LIST_DIR})
set(_report_css ${_report_dir}/report_assets/report.css)
set(_report_js ${_report_dir}/report_assets/report.js)
set(_report_gen ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cpp)
add_custom_command(OUTPUT ${_report_gen}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_report_gen} -DCSS=${_report_css} -DJS=${_report_js}
          -P ${_report_dir}/report_assets/embed_assets.cmake
  DEPENDS ${_report_css} ${_report_js} ${_report_dir}/report_assets/embed_assets.cmake
  COMMENT "Embedding report.html assets" VERBATIM)
add_library(sitesim_report STATIC
  ${_report_dir}/report_html.cpp
  ${_report_dir}/report_layout.cpp
  ${_report_dir}/report_replay.cpp
  ${_report_dir}/report_st.cpp
  ${_report_dir}/report_thin.cpp
  ${_report_gen})
target_include_directories(sitesim_report PUBLIC ${_report_dir})
target_link_libraries(sitesim_report PUBLIC sitesim::activities sitesim::planning nlohmann_json::nlohmann_json)
sitesim_set_warnings(sitesim_report)
list(APPEND SITESIM_APP_LIBS sitesim_report)
list(APPEND SITESIM_APP_SOURCES ${_report_dir}/report_write.cpp)
