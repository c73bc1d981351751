include(GoogleTest)
# One test executable per module: tests/<module>/*.cpp -> <module>_test.
function(fpx_test_suite module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_test ${sources})
  target_link_libraries(${module}_test PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${module}_test PRIVATE
    FPX_DATA_DIR="${FPX_DATA_DIR}" FPX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FPX_BINARY="$<TARGET_FILE:fpx>")
  target_include_directories(${module}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  fpx_warnings(${module}_test)
  # The label names the suite's module: ctest -L floorplan (scripts/test.sh --modules).
  gtest_discover_tests(${module}_test DISCOVERY_TIMEOUT 60 PROPERTIES
    ENVIRONMENT "FPX_DATA_DIR=${FPX_DATA_DIR}" LABELS ${module})
endfunction()

fpx_test_suite(geometry fpx::geometry)
fpx_test_suite(floorplan fpx::floorplan nlohmann_json::nlohmann_json)
fpx_test_suite(coverage fpx::coverage)
if(TARGET coverage_test)
  # tsp_alpha_test checks the solver's internal alpha-nearness.
  target_include_directories(coverage_test PRIVATE ${CMAKE_SOURCE_DIR}/coverage/src)
endif()
fpx_test_suite(render fpx::render)
fpx_test_suite(explorer fpx::explorer)
fpx_test_suite(evaluation fpx::evaluation)
fpx_test_suite(cli fpx::geometry nlohmann_json::nlohmann_json)
fpx_test_suite(fuzz fpx_fuzz_targets)
if(TARGET explorer_test)
  # voxel_map_test reads the .bt back with octomap's own reader.
  target_include_directories(explorer_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(explorer_test PRIVATE ${OCTOMAP_LIBRARIES})
endif()
if(TARGET floorplan_test)
  # single_thread_kdtree_test checks an internal PCL adapter against PCL's own tree.
  target_include_directories(floorplan_test PRIVATE ${CMAKE_SOURCE_DIR}/floorplan/src)
  target_include_directories(floorplan_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(floorplan_test PRIVATE ${PCL_LIBRARIES})
endif()
if(TARGET coverage_test)
  # The route free-space test reads the source maps itself (OpenCV, yaml-cpp), not via fpx.
  target_link_libraries(coverage_test PRIVATE opencv_core opencv_imgcodecs yaml-cpp)
  target_include_directories(coverage_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
if(TARGET cli_test)
  add_dependencies(cli_test fpx)
endif()
# fpx sweep --slurm against a real slurmctld + slurmd on localhost (needs root and slurm-wlm +
# munge; exits 77 = skipped otherwise).
add_test(NAME slurm_localhost
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_localhost_test.sh $<TARGET_FILE:fpx>)
set_tests_properties(slurm_localhost PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 420)
# The module graph has no upward include (cmake/check_layers.cmake draws it).
add_test(NAME module_layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(module_layers PROPERTIES LABELS layout)

# cmake --install into a temporary prefix; examples/consumer builds against it.
if(FPX_FUZZ OR FPX_SANITIZE)
  string(JOIN " " FPX_CONSUMER_FLAGS ${FPX_SANITIZER_FLAGS})
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_consumer_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER}
                 "${FPX_CONSUMER_FLAGS}" "$<$<TARGET_EXISTS:fpx_python>:${Python_EXECUTABLE}>")
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)
# The scripts that make the docs' tables, against hand-computed figures (the standard
# library only: no fpx build needed).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME scripts.time_to_coverage
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_time_to_coverage
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(scripts.time_to_coverage PROPERTIES LABELS scripts TIMEOUT 60)
  add_test(NAME scripts.flight_budget
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_flight_budget
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(scripts.flight_budget PROPERTIES LABELS scripts TIMEOUT 60)
  add_test(NAME scripts.drift_budget
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_drift_budget
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(scripts.drift_budget PROPERTIES LABELS scripts TIMEOUT 60)
  add_test(NAME scripts.seed_power
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_seed_power
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(scripts.seed_power PROPERTIES LABELS scripts TIMEOUT 60)
endif()
# The Python module's tests (unittest), one ctest per test class, with the module from
# the build tree.
if(TARGET fpx_python)
  foreach(case ImportPlan RouteAndCoverage Explore SimulateAndEvaluate)
    add_test(NAME python.${case} COMMAND ${Python_EXECUTABLE} -m unittest -v test_fpx.${case}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${case} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FPX_DATA_DIR=${FPX_DATA_DIR};FPX_SOURCE_DIR=${CMAKE_SOURCE_DIR};FPX_BINARY=$<TARGET_FILE:fpx>")
  endforeach()
endif()
