# Planners: the ExplorationPlanner framework and its agent view, the tree
# planners and their presets, frontier routes, the floor-plan reference and the
# move executor.
file(GLOB FPX_EXPLORER_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer_planning
  SOURCES ${FPX_EXPLORER_PLANNING_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::floorplan fpx::coverage fpx::render fpx::explorer_mapping
              fpx::explorer_sim
  PRIVATE_DEPS yaml-cpp)
