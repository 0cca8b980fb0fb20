# Code shared by the modules: material data, Digby's law, cap geometry and contact families,
# the interfaces and registries of the rate and contact laws (their implementations are in
# laws/), the creep integrator, input parameters, the command interface and the output contract.
add_library(pscreep_common STATIC
  cap_geometry.cc command.cc contact_family.cc contact_law.cc creep_integrator.cc digby.cc
  hdf5_file.cc input_error.cc installation.cc material.cc parameters.cc physical_ranges.cc hdf5_checksum.cc
  law_file_checks.cc progress.cc rate_law.cc run_directory.cc work_distribution.cc)
target_link_libraries(pscreep_common PUBLIC nlohmann_json::nlohmann_json)
pscreep_setup_target(pscreep_common)
# bin/ -> share/pscreep, the same in the build tree and the installed tree (app/CMakeLists.txt).
file(RELATIVE_PATH _data_from_bin /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/pscreep)
set_source_files_properties(installation.cc PROPERTIES COMPILE_DEFINITIONS PSCREEP_DATA_FROM_BIN="${_data_from_bin}")
# The version only where it is used, so that a new commit recompiles one file, not all.
set_source_files_properties(run_directory.cc PROPERTIES COMPILE_DEFINITIONS PSCREEP_VERSION="${PSCREEP_GIT_VERSION}")
