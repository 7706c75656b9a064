# site.dxf through the CLI on drawings written by ezdxf (Debian python3-ezdxf),
# run with pytest (python3-pytest); DXF files written by hand are in
# tests/activities/dxf_site_test.cpp, tests/invalid/dxf/ and tests/hostile/dxf/.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, where python3-ezdxf is installed
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME dxf.site_import
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
          --basetemp=${PROJECT_BINARY_DIR}/test-scratch/dxf-pytest)
set_tests_properties(dxf.site_import PROPERTIES ENVIRONMENT "SITESIM=$<TARGET_FILE:sitesim>" TIMEOUT 300)
