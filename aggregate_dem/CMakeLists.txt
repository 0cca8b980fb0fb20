# The DEM of sphere packs and the 1-D chains. Depends only on common/ (rate-law interface).
add_library(pscreep_dem STATIC
  creep_integrator.cc grain_chain.cc chain_creep.cc chain_command.cc
  sphere_pack.cc cell_list.cc contacts.cc equilibrium.cc pack_statistics.cc
  preparation.cc compaction.cc pack_io.cc aggregate_creep.cc aggregate_command.cc)
target_link_libraries(pscreep_dem PUBLIC pscreep_common Eigen3::Eigen)
pscreep_setup_target(pscreep_dem)
