# Calibration of eq. 7 against the contact FEM, the eq. 7 error report, and the pscreep
# executable (all commands: calibration is at the top of the dependency graph).
add_library(pscreep_calibration STATIC
  calibrate_command.cc calibrated_law.cc calibration_case.cc calibration_parameters.cc eq7_fit.cc
  eq7_trajectory.cc error_report.cc fem_case_runner.cc report_writer.cc sweep.cc)
target_link_libraries(pscreep_calibration PUBLIC pscreep_contact_fem pscreep_dem pscreep_common GSL::gsl)
pscreep_setup_target(pscreep_calibration)
# The report calls scripts/plot_eq7_report.py from the source tree.
target_compile_definitions(pscreep_calibration PRIVATE PSCREEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(pscreep pscreep.cc)
target_link_libraries(pscreep PUBLIC pscreep_calibration pscreep_dem pscreep_common)
pscreep_setup_target(pscreep)
set_target_properties(pscreep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
