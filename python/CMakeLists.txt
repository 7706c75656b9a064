# The Python module: the package python/sitesim/ with its native part
# sitesim/_native (pybind11), assembled in build/python/ so that
# `PYTHONPATH=build/python python3 -c 'import sitesim'` works after a build,
# and installed into the interpreter's site-packages by `cmake --install`.
set(SITESIM_PY_DIR ${PROJECT_BINARY_DIR}/python/sitesim)
set(_apps ${PROJECT_SOURCE_DIR}/apps/sitesim)
# summary.json is written by the CLI's own code, so the module's summary is the file's.
pybind11_add_module(sitesim_python MODULE sitesim_module.cpp
  ${_apps}/run_outputs.cpp ${_apps}/scenario_hash.cpp ${_apps}/sweep_record.cpp ${_apps}/number_format.cpp
  ${_apps}/csv_table.cpp ${_apps}/motion_rows.cpp
  ${_apps}/streamed_file.cpp ${_apps}/atomic_file.cpp ${_apps}/file_kind.cpp ${_apps}/cli_util.cpp
  ${_apps}/console_text.cpp ${_apps}/command.cpp)
target_include_directories(sitesim_python PRIVATE ${_apps})
target_link_libraries(sitesim_python PRIVATE sitesim::activities sitesim::planning sitesim::engine
  nlohmann_json::nlohmann_json Threads::Threads)
sitesim_set_warnings(sitesim_python)
set_target_properties(sitesim_python PROPERTIES OUTPUT_NAME _native LIBRARY_OUTPUT_DIRECTORY ${SITESIM_PY_DIR})
# The pure-Python part, copied next to it whenever it changes (a file
# dependency, so an edit of __init__.py alone reaches build/python too).
add_custom_command(OUTPUT ${SITESIM_PY_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sitesim/__init__.py
          ${SITESIM_PY_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sitesim/__init__.py)
add_custom_target(sitesim_python_package ALL DEPENDS ${SITESIM_PY_DIR}/__init__.py)
add_dependencies(sitesim_python sitesim_python_package)

# lib/python3.X/site-packages (a venv, ~/.local), or dist-packages for Debian's
# interpreter, whose path holds /usr/local/lib/python3.X/dist-packages: so the
# default prefix /usr/local gives a plain `import sitesim`.
if(NOT DEFINED SITESIM_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import sys, sysconfig
d = sysconfig.get_path("platlib", "posix_prefix", vars={"base": "/P", "platbase": "/P"})[3:]
if any(p.endswith("/dist-packages") for p in sys.path): d = d.replace("site-packages", "dist-packages")
print(d)]=]
    OUTPUT_VARIABLE _platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SITESIM_PYTHON_INSTALL_DIR ${_platlib} CACHE STRING "Where `cmake --install` puts the sitesim package (relative to the prefix)")
endif()
install(TARGETS sitesim_python LIBRARY DESTINATION ${SITESIM_PYTHON_INSTALL_DIR}/sitesim)
install(FILES sitesim/__init__.py DESTINATION ${SITESIM_PYTHON_INSTALL_DIR}/sitesim)

if(SITESIM_BUILD_TESTS)
  # pytest against the module as built (build/python), the CLI as the reference.
  foreach(t module docs_example dxf_geometry)
    add_test(NAME python.${t}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py
              --basetemp=${PROJECT_BINARY_DIR}/test-scratch/python-${t})
    set_tests_properties(python.${t} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SITESIM=$<TARGET_FILE:sitesim>")
  endforeach()
  # `cmake --install` puts a package that imports and runs from the prefix alone.
  add_test(NAME python.install
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
            ${SITESIM_PYTHON_INSTALL_DIR} ${PROJECT_BINARY_DIR}/test-scratch/python-install ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.install PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "installed sitesim [0-9.]+ ran [0-9]+ trips")
endif()
