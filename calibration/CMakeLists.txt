# Calibration of eq. 7 against the contact FEM, the eq. 7 error report, and the pscreep
# executable (all commands: calibration is at the top of the dependency graph).
add_library(pscreep_calibration STATIC
  calibrated_law.cc calibration_case.cc eq7_fit.cc eq7_trajectory.cc sweep.cc)
target_link_libraries(pscreep_calibration PUBLIC pscreep_dem pscreep_common GSL::gsl)
pscreep_setup_target(pscreep_calibration)

add_executable(pscreep pscreep.cc)
target_link_libraries(pscreep PUBLIC pscreep_calibration pscreep_dem pscreep_common)
target_link_libraries(pscreep PUBLIC pscreep_contact_fem)
pscreep_setup_target(pscreep)
set_target_properties(pscreep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
