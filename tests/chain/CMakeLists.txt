pscreep_add_test(NAME test_creep_integrator SOURCES test_creep_integrator.cc LIBS pscreep_common LABELS unit validation)
pscreep_add_test(NAME test_grain_chain SOURCES test_grain_chain.cc LIBS pscreep_dem GSL::gsl LABELS unit validation)
pscreep_add_test(NAME test_chain_cli SOURCES test_chain_cli.cc LIBS pscreep_common LABELS cli)
add_dependencies(test_chain_cli pscreep)
