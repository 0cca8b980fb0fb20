pscreep_add_test(NAME test_eq7_fit SOURCES test_eq7_fit.cc LIBS pscreep_calibration LABELS unit validation)
pscreep_add_test(NAME test_eq7_trajectory SOURCES test_eq7_trajectory.cc LIBS pscreep_calibration LABELS unit validation)
pscreep_add_test(NAME test_calibration_sweep SOURCES test_calibration_sweep.cc LIBS pscreep_calibration LABELS unit OWN_MAIN)
pscreep_add_test(NAME test_error_report SOURCES test_error_report.cc LIBS pscreep_calibration LABELS unit validation)
