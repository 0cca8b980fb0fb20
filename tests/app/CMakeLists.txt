# The installed tree stands alone (cmake --install, moved, runs a tiny calibration and report).
add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_install PROPERTIES LABELS cli TIMEOUT 300)
