# The agent's own map: OctoMap voxels, the obstacle memory of its depth images,
# view gain, segment checks and frontier cells. Knows nothing of the world.
file(GLOB FPX_EXPLORER_MAPPING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer_mapping
  SOURCES ${FPX_EXPLORER_MAPPING_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::render Eigen3::Eigen
  PRIVATE_DEPS ${OCTOMAP_LIBRARIES})
target_include_directories(fpx_explorer_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
