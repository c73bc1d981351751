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
    target_include_directories(fpx_${name}
                               PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(fpx_${name} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
    fpx_warnings(fpx_${name})
  else()
    add_library(fpx_${name} INTERFACE)
    target_include_directories(fpx_${name}
                               INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(fpx_${name} INTERFACE ${M_PUBLIC_DEPS})
  endif()
  add_library(fpx::${name} ALIAS fpx_${name})
  # Installed as fpx::<name> (fpxConfig.cmake), with the public headers.
  set_target_properties(fpx_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS fpx_${name} EXPORT fpxTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
