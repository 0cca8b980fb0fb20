# The constitutive analysis on synthetic runs with known exponents; `pscreep analyze` end to end.
pscreep_add_test(NAME aggregate_analysis SOURCES test_analysis.cc LIBS pscreep_analysis LABELS validation TIMEOUT 120)
pscreep_add_test(NAME aggregate_analyze_cli SOURCES test_analyze_cli.cc LIBS pscreep_common LABELS cli TIMEOUT 300)
add_dependencies(aggregate_analyze_cli pscreep)
