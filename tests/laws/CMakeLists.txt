# The laws (laws/): eq. 7 and its extended forms, the flat geometries, the registries.
pscreep_add_test(NAME test_rate_law SOURCES test_rate_law.cc LIBS ${PSCREEP_LAWS} pscreep_common GSL::gsl
                 LABELS unit validation)
# A law added as one file plus its registration, linked only into this test and chosen by name.
pscreep_add_test(NAME test_law_plugins SOURCES test_law_plugins.cc linear_stress_rate_law.cc
                 flat_punch_contact_law.cc LIBS pscreep_chain LABELS unit)
pscreep_add_test(NAME test_flat_geometry SOURCES test_flat_geometry.cc LIBS pscreep_calibration LABELS unit validation)
pscreep_add_test(NAME test_stress_shape_law SOURCES test_stress_shape_law.cc LIBS pscreep_calibration LABELS unit validation)
pscreep_add_test(NAME test_nonlinear_film_law SOURCES test_nonlinear_film_law.cc LIBS pscreep_calibration LABELS unit validation)
