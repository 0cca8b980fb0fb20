# The executable end to end, across commands: the fuzzed input surface (every bad input is one
# line, exit status 2, nothing written) and the regression references of the examples.
pscreep_add_test(NAME cli_bad_input SOURCES test_bad_input.cc LIBS pscreep_calibration LABELS cli TIMEOUT 600)
add_dependencies(cli_bad_input pscreep)

pscreep_add_test_run(NAME cli_bad_input_full EXECUTABLE cli_bad_input LABELS heavy TIMEOUT 3600)
set_tests_properties(cli_bad_input_full PROPERTIES ENVIRONMENT "PSCREEP_FUZZ=full")
