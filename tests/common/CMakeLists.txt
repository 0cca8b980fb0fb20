pscreep_add_test(NAME test_material SOURCES test_material.cc LIBS pscreep_common LABELS unit)
pscreep_add_test(NAME test_digby SOURCES test_digby.cc LIBS pscreep_common LABELS unit validation)
pscreep_add_test(NAME test_cap_geometry SOURCES test_cap_geometry.cc LIBS pscreep_common LABELS unit)
pscreep_add_test(NAME test_contact_family SOURCES test_contact_family.cc LIBS pscreep_common LABELS unit)
pscreep_add_test(NAME test_rate_law SOURCES test_rate_law.cc LIBS ${PSCREEP_LAWS} pscreep_common GSL::gsl
                 LABELS unit validation)
# A law added as one file plus its registration, linked only into this test and chosen by name.
pscreep_add_test(NAME test_law_plugins SOURCES test_law_plugins.cc linear_stress_rate_law.cc
                 flat_punch_contact_law.cc LIBS pscreep_aggregate_dem LABELS unit)
pscreep_add_test(NAME test_parameters SOURCES test_parameters.cc LIBS pscreep_common LABELS unit)
pscreep_add_test(NAME test_run_directory SOURCES test_run_directory.cc LIBS pscreep_common LABELS unit)
pscreep_add_test(NAME test_work_distribution SOURCES test_work_distribution.cc LIBS pscreep_common LABELS unit)
