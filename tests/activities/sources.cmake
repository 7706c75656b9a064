set(SITESIM_ACTIVITIES_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/loader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/invalid_corpus_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loader_robustness_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/docs_examples_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runner_queueing_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runner_test.cpp
)
