# sitesim_set_warnings(target): the project's warning flags, PRIVATE so that
# consumers of the libraries do not inherit them.
function(sitesim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wconversion -Wno-sign-conversion -Wnull-dereference -Wimplicit-fallthrough)
  # GCC 12 reports false positives at -O3: -Wmaybe-uninitialized from inlined
  # Boost.Geometry code (rescale_policy), and -Wrestrict from std::string's
  # operator+ (GCC bug 105329). The definite -Wuninitialized stays on.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-restrict)
  endif()
  # Clang 14 leaves C++14 sized deallocation off (engine's aligned allocator uses it).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(${target} PRIVATE -fsized-deallocation)
  endif()
  if(SITESIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SITESIM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(SITESIM_FUZZ_ACTIVE)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize-recover=all)
  endif()
endfunction()
