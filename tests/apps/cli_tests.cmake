# The command line itself: --help and docs/cli.md agree, --version, usage errors.
list(APPEND SITESIM_APPS_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/cli_docs_test.cpp)
