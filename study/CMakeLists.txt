# The study driver's matrix and runner (`pscreep study`): runs of the aggregate and chain
# commands in their own directories, cached, resumed and spread over MPI ranks.
add_library(pscreep_study STATIC study_matrix.cc study_plan.cc study_runner.cc study_command.cc)
target_link_libraries(pscreep_study PUBLIC pscreep_analysis pscreep_aggregate_dem pscreep_chain pscreep_common)
pscreep_setup_target(pscreep_study)
