# App sources other than the self-registering <name>_command.cpp files.
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/number_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/csv_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_outputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motion_rows.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario_hash.cpp
  ${CMAKE_CURRENT_LIST_DIR}/streamed_file.cpp
)
# Output files: one atomic file (atomic_file.cpp), an atomic set of files in a
# directory (output_set.cpp), text for the console (console_text.cpp).
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/file_kind.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/staging_cleanup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/console_text.cpp
)
