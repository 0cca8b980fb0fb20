# The DEM of sphere packs and the 1-D chains. Depends on common/ and the laws.
add_library(pscreep_aggregate_dem STATIC
  grain_chain.cc chain_creep.cc chain_command.cc
  sphere_pack.cc cell_list.cc contacts.cc equilibrium.cc pack_statistics.cc
  preparation.cc compaction.cc pack_io.cc aggregate_creep.cc aggregate_command.cc)
target_link_libraries(pscreep_aggregate_dem PUBLIC ${PSCREEP_LAWS} pscreep_common Eigen3::Eigen)
pscreep_setup_target(pscreep_aggregate_dem)
add_library(pscreep_dem ALIAS pscreep_aggregate_dem)  # former name, still used by tests/aggregate_dem
