file(GLOB FPX_EVALUATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(evaluation
  SOURCES ${FPX_EVALUATION_SOURCES}
  PUBLIC_DEPS fpx::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
