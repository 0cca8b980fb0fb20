# The installed tree stands alone (cmake --install, moved, runs a tiny calibration and report).
add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_install PROPERTIES LABELS cli TIMEOUT 300)
# The executable end to end, across commands: the fuzzed input surface (every bad input is one
# line, exit status 2, nothing written) and the regression references of the examples.
# Default set: a representative case of each class (about 30 runs, under 30 s); heavy: all.
# Each case is a single-process pscreep run: Open MPI's singleton start without its daemon
# (ess_singleton_isolated) and without probing the network layers (pml ob1) saves about half a
# second of each start-up (other MPI libraries ignore these variables).
set(pscreep_single_process_mpi "OMPI_MCA_ess_singleton_isolated=1;OMPI_MCA_pml=ob1")
pscreep_add_test(NAME cli_bad_input SOURCES test_bad_input.cc LIBS pscreep_calibration LABELS cli TIMEOUT 120)
add_dependencies(cli_bad_input pscreep)
set_tests_properties(cli_bad_input PROPERTIES ENVIRONMENT "${pscreep_single_process_mpi}")

# Every example's key results against tests/reference/*.json (regenerate deliberately with
# scripts/update_references.sh). The default set runs the shortened variants; heavy the full ones.
pscreep_add_test(NAME regression_references SOURCES test_regression_references.cc LIBS pscreep_common
                 LABELS cli TIMEOUT 900)
add_dependencies(regression_references pscreep)
set_tests_properties(regression_references PROPERTIES ENVIRONMENT "PSCREEP_REFERENCE_VARIANT=default")
pscreep_add_test_run(NAME regression_references_full EXECUTABLE regression_references LABELS heavy TIMEOUT 36000)
set_tests_properties(regression_references_full PROPERTIES ENVIRONMENT "PSCREEP_REFERENCE_VARIANT=full")
pscreep_add_test_run(NAME cli_bad_input_full EXECUTABLE cli_bad_input LABELS heavy TIMEOUT 3600)
set_tests_properties(cli_bad_input_full PROPERTIES ENVIRONMENT "PSCREEP_FUZZ=full;${pscreep_single_process_mpi}")
