# Metrics on trajectories and maps: association, alignment, ATE, RPE, planar
# error, re-localization and its run evaluation, sample statistics, bootstrap.
# Depends on geometry only, so the explorer's run summaries can use it.
file(GLOB FPX_EVALUATION_METRICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(evaluation_metrics
  SOURCES ${FPX_EVALUATION_METRICS_SOURCES}
  PUBLIC_DEPS fpx::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
