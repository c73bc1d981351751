# Experiments: sweep grids and manifests, running them as processes (local or
# Slurm), the re-localization of a run directory, the result tables (run
# summaries through the explorer's reader), aggregation and baseline comparison.
file(GLOB FPX_EVALUATION_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fpx_module(evaluation_experiments
  SOURCES ${FPX_EVALUATION_EXPERIMENTS_SOURCES}
  PUBLIC_DEPS fpx::geometry fpx::evaluation_metrics fpx::explorer
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
