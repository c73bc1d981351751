# evaluation: sub-libraries metrics <- experiments <- report; fpx::evaluation
# is all three (an interface target).
add_subdirectory(metrics)
add_subdirectory(experiments)
add_subdirectory(report)
add_library(fpx_evaluation INTERFACE)
target_link_libraries(fpx_evaluation INTERFACE fpx::evaluation_metrics
                      fpx::evaluation_experiments fpx::evaluation_report)
add_library(fpx::evaluation ALIAS fpx_evaluation)
set_target_properties(fpx_evaluation PROPERTIES EXPORT_NAME evaluation)
install(TARGETS fpx_evaluation EXPORT fpxTargets)
