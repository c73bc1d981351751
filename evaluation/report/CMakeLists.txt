# Reports: the HTML report of a sweep, its tables and SVG charts.
file(GLOB FPX_EVALUATION_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(evaluation_report
  SOURCES ${FPX_EVALUATION_REPORT_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::evaluation_metrics fpx::evaluation_experiments
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
