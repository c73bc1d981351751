# The simulated world and agent: world meshes and landmarks, MAV kinematics,
# odometry and loop closure with their pose graph, the given-path simulation,
# fidelity profiles, re-localization queries and run logs.
file(GLOB FPX_EXPLORER_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer_sim
  SOURCES ${FPX_EXPLORER_SIM_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::floorplan fpx::render fpx::explorer_mapping
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS Ceres::ceres yaml-cpp)
