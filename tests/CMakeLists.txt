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
  gtest_discover_tests(${module}_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "FPX_DATA_DIR=${FPX_DATA_DIR}")
endfunction()

fpx_test_suite(geometry fpx::geometry)
fpx_test_suite(floorplan fpx::floorplan nlohmann_json::nlohmann_json)
fpx_test_suite(coverage fpx::coverage)
fpx_test_suite(render fpx::render)
fpx_test_suite(explorer fpx::explorer)
fpx_test_suite(evaluation fpx::evaluation)
fpx_test_suite(cli fpx::geometry nlohmann_json::nlohmann_json)
