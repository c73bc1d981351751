# explorer: sub-libraries mapping <- sim <- planning, and the explore facade
# (one run: planner, simulation and move executor; its summary files).
add_subdirectory(mapping)
add_subdirectory(sim)
add_subdirectory(planning)
file(GLOB FPX_EXPLORER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer
  SOURCES ${FPX_EXPLORER_SOURCES}
  PUBLIC_DEPS fpx::explorer_mapping fpx::explorer_sim fpx::explorer_planning
              fpx::evaluation_metrics nlohmann_json::nlohmann_json
  PRIVATE_DEPS fpx::coverage)
