# The pscreep executable: main() and the list of commands.
add_executable(pscreep pscreep.cc)
target_link_libraries(pscreep PRIVATE pscreep_study pscreep_analysis pscreep_calibration pscreep_chain
                      pscreep_aggregate_dem pscreep_contact_fem pscreep_common)
pscreep_setup_target(pscreep)
set_target_properties(pscreep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS pscreep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# What pscreep runs at run time lives in share/pscreep, found relative to the executable
# (common/installation.h): copied there in the build tree, installed there by cmake --install.
set(pscreep_runtime_files ${PROJECT_SOURCE_DIR}/scripts/plot_eq7_report.py ${PROJECT_SOURCE_DIR}/scripts/plot_analysis.py)
foreach(f ${pscreep_runtime_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/pscreep/${name} COPYONLY)
endforeach()
install(PROGRAMS ${pscreep_runtime_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/pscreep)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pscreep/examples)
