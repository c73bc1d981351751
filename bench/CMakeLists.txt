# Each bench/<name>_bench.cpp is one Google Benchmark executable.
file(GLOB FPX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${FPX_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fpx::geometry fpx::floorplan fpx::coverage fpx::render
                                        fpx::explorer fpx::evaluation benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FPX_DATA_DIR="${FPX_DATA_DIR}")
  fpx_warnings(${name})
endforeach()

# render_bench also times OctoMap's castRay against Embree and reads the maze asset.
if(TARGET render_bench)
  target_include_directories(render_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(render_bench PRIVATE ${OCTOMAP_LIBRARIES})
  target_compile_definitions(render_bench PRIVATE FPX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
