# Code shared by the modules: material data, Digby's law, cap geometry, the rate-law
# interface, input parameters, the command driver and the output contract.
add_library(pscreep_common STATIC
  cap_geometry.cc command.cc digby.cc hdf5_file.cc input_error.cc material.cc
  parameters.cc physical_ranges.cc hdf5_checksum.cc law_file_checks.cc progress.cc rate_law.cc run_directory.cc)
target_link_libraries(pscreep_common PUBLIC nlohmann_json::nlohmann_json)
pscreep_setup_target(pscreep_common)
