# App sources other than the self-registering <name>_command.cpp files.
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/number_format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_outputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/streamed_file.cpp
)
