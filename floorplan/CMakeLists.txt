file(GLOB FPX_FLOORPLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(floorplan
  SOURCES ${FPX_FLOORPLAN_SOURCES}
  PUBLIC_DEPS fpx::geometry
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json
               ${PCL_LIBRARIES})
# PCL (GICP) is used by src/gicp_match.cpp only; its headers are third-party.
target_include_directories(fpx_floorplan SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# GCC 12 reports -Warray-bounds false positives inside PCL's GICP templates
# (Eigen SSE loads of 3-vectors) instantiated in this file.
set_source_files_properties(src/gicp_match.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
