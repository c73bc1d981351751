file(GLOB FPX_EXPLORER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer
  SOURCES ${FPX_EXPLORER_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::floorplan fpx::coverage fpx::render fpx::evaluation
  PRIVATE_DEPS Ceres::ceres ${OCTOMAP_LIBRARIES} yaml-cpp)
# Built-in planner presets (assets/planners/*.yaml) are found through the source tree.
target_compile_definitions(fpx_explorer PRIVATE FPX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(fpx_explorer SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
