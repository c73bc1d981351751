file(GLOB FPX_EXPLORER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(explorer
  SOURCES ${FPX_EXPLORER_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::floorplan fpx::coverage fpx::render fpx::evaluation
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS Ceres::ceres ${OCTOMAP_LIBRARIES} yaml-cpp)
target_include_directories(fpx_explorer SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
