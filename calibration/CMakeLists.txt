# The pscreep executable (all commands) and, later, the calibration of eq. 7.
add_executable(pscreep pscreep.cc)
target_link_libraries(pscreep PUBLIC pscreep_dem pscreep_common)
pscreep_setup_target(pscreep)
set_target_properties(pscreep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
