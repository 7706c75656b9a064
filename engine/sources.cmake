# Sources of sitesim::engine (the discrete-event kernel), listed explicitly.
set(SITESIM_ENGINE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/src/assert.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/event_queue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/event_queue_tiers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/simulation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/process.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/resource.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/level.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/signal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/random.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/distributions.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/student_t.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/trace.cpp
)
