# `pscreep study` end to end: layout, cache, kill and resume, two MPI ranks, a failed run.
pscreep_add_test(NAME aggregate_study_cli SOURCES test_study_cli.cc LIBS pscreep_common LABELS cli TIMEOUT 300)
add_dependencies(aggregate_study_cli pscreep)
