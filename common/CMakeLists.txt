# Code shared by the modules: material data, Digby's law, cap geometry and contact families,
# the interfaces and registries of the rate and contact laws (their implementations are in
# laws/), the creep integrator, input parameters, the command interface and the output contract.
add_library(pscreep_common STATIC
  blas_threads.cc cap_geometry.cc command.cc contact_family.cc flat_geometry.cc plugin_json.cc contact_law.cc creep_integrator.cc digby.cc
  hdf5_file.cc input_error.cc installation.cc material.cc parameters.cc physical_ranges.cc hdf5_checksum.cc
  law_file_checks.cc progress.cc creep_conditions.cc rate_law.cc resume.cc run_directory.cc run_journal.cc run_manifest.cc
  test_hooks.cc text.cc
  work_distribution.cc)
target_link_libraries(pscreep_common PUBLIC nlohmann_json::nlohmann_json)
pscreep_setup_target(pscreep_common)
# bin/ -> share/pscreep, the same in the build tree and the installed tree (app/CMakeLists.txt).
file(RELATIVE_PATH _data_from_bin /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/pscreep)
set_source_files_properties(installation.cc PROPERTIES COMPILE_DEFINITIONS PSCREEP_DATA_FROM_BIN="${_data_from_bin}")
# The version of the tree at build time (not at configure time: a rebuild after a new commit
# must not record the old one), in one generated file rewritten only when it changes.
set(_version_cc ${CMAKE_CURRENT_BINARY_DIR}/built_version.cc)
add_custom_target(pscreep_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${_version_cc}
          -DFALLBACK=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${_version_cc}
  COMMENT "pscreep version of the source tree")
target_sources(pscreep_common PRIVATE ${_version_cc})
set_source_files_properties(${_version_cc} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)  # one string
add_dependencies(pscreep_common pscreep_version)
