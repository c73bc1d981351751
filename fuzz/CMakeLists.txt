# Fuzz targets: fuzz/<target>_fuzz.cpp, each one reader fed arbitrary bytes. The
# library is what both the libFuzzer harnesses (FPX_FUZZ=ON, clang) and the
# regression test tests/fuzz/ (every input under tests/data/fuzz_regressions/)
# run, so a crash found by the fuzzer is replayed by ctest through the same code.
if(NOT FPX_FUZZ AND NOT FPX_BUILD_TESTS)
  return()
endif()

file(GLOB FPX_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
add_library(fpx_fuzz_targets STATIC ${FPX_FUZZ_TARGET_SOURCES} fuzz_target.cpp checks.cpp targets.cpp)
target_include_directories(fpx_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fpx_fuzz_targets PUBLIC fpx::floorplan fpx::explorer fpx::evaluation
                                              fpx::coverage)
fpx_warnings(fpx_fuzz_targets)

if(FPX_FUZZ)
  # One executable per target, in <build>/fuzz/: fuzz_<target>.
  set(FPX_FUZZ_EXECUTABLES)
  foreach(source ${FPX_FUZZ_TARGET_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" target ${name})
    add_executable(fuzz_${target} libfuzzer_entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE FPX_FUZZ_RUN=run_${target})
    target_link_libraries(fuzz_${target} PRIVATE fpx_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${CMAKE_BINARY_DIR}/fuzz)
    fpx_warnings(fuzz_${target})
    list(APPEND FPX_FUZZ_EXECUTABLES fuzz_${target})
  endforeach()
  add_custom_target(fuzz_all DEPENDS ${FPX_FUZZ_EXECUTABLES})
endif()
