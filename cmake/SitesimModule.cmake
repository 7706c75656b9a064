# sitesim_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per module, target sitesim_<name>, alias sitesim::<name>.
# Public headers live in <module>/include/sitesim/<name>/, private ones in src/.
# A module sees only the include directories of the modules it links, so a
# forbidden include (engine <-> planning) fails to compile instead of hiding.
function(sitesim_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sitesim_${name} STATIC ${M_SOURCES})
  add_library(sitesim::${name} ALIAS sitesim_${name})
  set_target_properties(sitesim_${name} PROPERTIES EXPORT_NAME ${name}
    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(sitesim_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(sitesim_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  target_compile_features(sitesim_${name} PUBLIC cxx_std_20)
  sitesim_set_warnings(sitesim_${name})
  set_property(GLOBAL APPEND PROPERTY SITESIM_MODULES sitesim_${name})
endfunction()
