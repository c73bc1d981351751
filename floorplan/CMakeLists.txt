file(GLOB FPX_FLOORPLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(floorplan
  SOURCES ${FPX_FLOORPLAN_SOURCES}
  PUBLIC_DEPS fpx::geometry
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
