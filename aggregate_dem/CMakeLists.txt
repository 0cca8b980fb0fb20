# The DEM of sphere packs (3-D), serial and distributed. Depends on common/ and the laws.
add_library(pscreep_aggregate_dem STATIC
  parallel.cc
  pack_energy.cc linear_solver.cc fire_relaxation.cc
  sphere_pack.cc loading_path.cc cell_list.cc contacts.cc equilibrium.cc local_equilibrium.cc pack_statistics.cc
  preparation.cc compaction.cc pack_io.cc mirror_tiling.cc aggregate_creep.cc aggregate_command.cc
  distributed/distributed_pack.cc distributed/distributed_energy.cc distributed/krylov_solver.cc distributed/gathered_system.cc
  distributed/distributed_equilibrium.cc)
# CHOLMOD (SuiteSparse, installed with deal.II) for the supernodal Cholesky of Newton; TBB for threads.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
find_package(TBB REQUIRED)
# libgomp, only to keep CHOLMOD's OpenMP to one thread (omp_set_num_threads; no -fopenmp here)
find_library(GOMP_LIBRARY NAMES gomp libgomp.so.1 HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES} REQUIRED)
target_include_directories(pscreep_aggregate_dem SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(pscreep_aggregate_dem PUBLIC ${PSCREEP_LAWS} pscreep_common Eigen3::Eigen ${CHOLMOD_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY} TBB::tbb ${GOMP_LIBRARY})
pscreep_setup_target(pscreep_aggregate_dem)
