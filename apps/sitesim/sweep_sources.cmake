# Sources of `sitesim sweep`, `merge` and `check` besides their *_command.cpp.
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/sweep_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_svg.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_reading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/merge_runs.cpp
)
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/check_eval.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_sweep.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_trend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/junit_xml.cpp
)
# `sweep --resume` and `sweep --slurm`.
list(APPEND SITESIM_APP_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/sweep_resume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_slurm.cpp
)
