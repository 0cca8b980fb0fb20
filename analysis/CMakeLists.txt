# The constitutive analysis of creep runs (`pscreep analyze`): smoothing, exponents, n, H, m,
# the classic-law tests, tables, and the command. Depends on common/ only (it reads run
# directories).
add_library(pscreep_analysis STATIC
  creep_run.cc line_fit.cc smooth_creep_curve.cc creep_exponents.cc apparent_parameters.cc
  classic_law_test.cc late_prefactor.cc paper_results.cc study_analysis.cc analysis_tables.cc analyze_command.cc)
target_link_libraries(pscreep_analysis PUBLIC pscreep_common Eigen3::Eigen nlohmann_json::nlohmann_json)
pscreep_setup_target(pscreep_analysis)
