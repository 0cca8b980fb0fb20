# contact_fem: part 1 (elastic contact) and part 2 (evolution). Default labels run fast
# variants; heavy = full convergence studies; bench = timings.
pscreep_add_test(NAME test_contact_elastic SOURCES test_contact_elastic.cc
                 LIBS pscreep_contact_fem LABELS validation TIMEOUT 300)
pscreep_add_test(NAME test_contact_bad_input SOURCES test_contact_bad_input.cc
                 LIBS pscreep_contact_fem LABELS unit TIMEOUT 120)
pscreep_add_test(NAME test_contact_elastic_convergence SOURCES test_contact_elastic_convergence.cc
                 LIBS pscreep_contact_fem LABELS heavy TIMEOUT 1800)
pscreep_add_test(NAME bench_contact_elastic SOURCES bench_contact_elastic.cc
                 LIBS pscreep_contact_fem LABELS bench TIMEOUT 1800)
pscreep_add_test(NAME test_contact_cli SOURCES test_contact_cli.cc LIBS pscreep_common LABELS cli TIMEOUT 300)
add_dependencies(test_contact_cli pscreep)
pscreep_add_test(NAME test_film_diffusion SOURCES test_film_diffusion.cc
                 LIBS pscreep_contact_fem GSL::gsl LABELS validation TIMEOUT 300)
pscreep_add_test(NAME test_step_controller SOURCES test_step_controller.cc
                 LIBS pscreep_contact_fem LABELS unit TIMEOUT 60)
pscreep_add_test(NAME test_contact_evolution SOURCES test_contact_evolution.cc
                 LIBS pscreep_contact_fem LABELS validation TIMEOUT 600)
pscreep_add_test(NAME bench_contact_evolution SOURCES bench_contact_evolution.cc
                 LIBS pscreep_contact_fem LABELS bench TIMEOUT 1800)
pscreep_add_test(NAME test_contact_evolution_convergence SOURCES test_contact_evolution_convergence.cc
                 LIBS pscreep_contact_fem LABELS heavy TIMEOUT 3600)
