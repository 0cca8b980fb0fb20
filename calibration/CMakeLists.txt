# Calibration of eq. 7 against the contact FEM and the eq. 7 error report (calibration is at
# the top of the library graph: it uses contact_fem and aggregate_dem).
add_library(pscreep_calibration STATIC
  aggregate_check.cc calibrate_command.cc calibrated_law.cc calibration_case.cc calibration_fit.cc calibration_parameters.cc compared_laws.cc
  convergence_path.cc convergence_time_fit.cc effective_flat.cc eq7_fit.cc eq7_trajectory.cc error_report.cc fem_case_runner.cc
  least_squares.cc matrix_design.cc report_writer.cc sweep.cc)
target_link_libraries(pscreep_calibration PUBLIC pscreep_contact_fem pscreep_aggregate_dem pscreep_common GSL::gsl)
pscreep_setup_target(pscreep_calibration)
