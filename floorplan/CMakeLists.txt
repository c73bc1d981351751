file(GLOB FPX_FLOORPLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(floorplan
  SOURCES ${FPX_FLOORPLAN_SOURCES}
  PUBLIC_DEPS fpx::geometry
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
# Built-in environments (assets/environments/*.yaml) are found through the source tree.
target_compile_definitions(fpx_floorplan PRIVATE FPX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
