# Warnings as errors for project code only (third-party headers are SYSTEM).
function(fpx_warnings target)
  # -Wno-restrict: GCC 12 reports false positives inside std::string at -O3
  # (GCC bug 105329); clang has no such option.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                                           -Wno-unused-parameter
                                           $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# fpx_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates fpx_<name> with alias fpx::<name>, public headers in <name>/include.
function(fpx_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(M_SOURCES)
    add_library(fpx_${name} STATIC ${M_SOURCES})
    target_include_directories(fpx_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(fpx_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    fpx_warnings(fpx_${name})
  else()
    add_library(fpx_${name} INTERFACE)
    target_include_directories(fpx_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(fpx_${name} INTERFACE ${M_PUBLIC_DEPS})
  endif()
  add_library(fpx::${name} ALIAS fpx_${name})
endfunction()
