file(GLOB FPX_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(geometry
  SOURCES ${FPX_GEOMETRY_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen CGAL::CGAL nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::polyclipping)
