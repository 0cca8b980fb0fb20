pscreep_add_test(NAME test_grain_chain SOURCES test_grain_chain.cc LIBS pscreep_chain GSL::gsl LABELS unit validation)
pscreep_add_test(NAME test_chain_cli SOURCES test_chain_cli.cc LIBS pscreep_common LABELS cli)
add_dependencies(test_chain_cli pscreep)
