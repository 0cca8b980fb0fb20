# aggregate_dem: random packs, equilibrium, preparation, compaction, 3-D creep.
pscreep_add_test(NAME aggregate_lattice SOURCES test_lattice.cc LIBS pscreep_aggregate_dem LABELS validation TIMEOUT 120)
pscreep_add_test(NAME aggregate_pack SOURCES test_pack.cc LIBS pscreep_aggregate_dem LABELS validation TIMEOUT 300)
pscreep_add_test(NAME aggregate_pack_io SOURCES test_pack_io.cc LIBS pscreep_aggregate_dem LABELS unit TIMEOUT 60)
pscreep_add_test(NAME aggregate_mirror_tiling SOURCES test_mirror_tiling.cc LIBS pscreep_aggregate_dem LABELS unit TIMEOUT 60)
pscreep_add_test(NAME aggregate_periodic SOURCES test_periodic.cc LIBS pscreep_aggregate_dem LABELS unit TIMEOUT 60)
pscreep_add_test(NAME aggregate_loading_paths SOURCES test_loading_paths.cc LIBS pscreep_aggregate_dem LABELS validation TIMEOUT 300)
pscreep_add_test(NAME aggregate_cli SOURCES test_aggregate_cli.cc LIBS pscreep_common LABELS cli TIMEOUT 300)
add_dependencies(aggregate_cli pscreep)
pscreep_add_test(NAME aggregate_creep SOURCES test_creep.cc LIBS pscreep_aggregate_dem LABELS validation TIMEOUT 300)
pscreep_add_test(NAME aggregate_bench SOURCES bench_aggregate.cc LIBS pscreep_aggregate_dem LABELS bench TIMEOUT 1800)
pscreep_add_test(NAME aggregate_equilibrium_solvers SOURCES test_equilibrium_solvers.cc LIBS pscreep_aggregate_dem LABELS validation TIMEOUT 300)
pscreep_add_test(NAME aggregate_local_equilibrium SOURCES test_local_equilibrium.cc LIBS pscreep_aggregate_dem LABELS unit TIMEOUT 60)
# One stress-controlled equilibrium of the 2^3 and 3^3 mirror tilings of a prepared 4000-sphere
# pack (32000 and 108000 spheres) through the benchmark script; prepares the pack first
# (~300 s CPU) unless PSCREEP_PACK4000 names one.
add_test(NAME aggregate_bench_equilibrium1e5
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/benchmark_aggregate.sh -b $<TARGET_FILE:pscreep> equilibrium32k equilibrium1e5)
set_tests_properties(aggregate_bench_equilibrium1e5 PROPERTIES LABELS "bench" TIMEOUT 3600)
# The flat geometry in the DEM and the chain against the cap and the calibration's one-contact model.
pscreep_add_test(NAME aggregate_flat_geometry SOURCES test_flat_geometry_dem.cc LIBS pscreep_aggregate_dem pscreep_chain pscreep_calibration LABELS unit TIMEOUT 60)
# One pack over two MPI ranks against one rank and the serial solver (label mpi); the
# stress-controlled 2000-sphere case as a test of its own (36 s on 2 cores at load 2.4).
pscreep_add_test(NAME aggregate_distributed_equilibrium SOURCES test_distributed_equilibrium.cc LIBS pscreep_aggregate_dem
                 LABELS mpi TIMEOUT 300 OWN_MAIN MPI_RANKS 2 ARGS "--gtest_filter=-*TwoThousand*")
pscreep_add_test_run(NAME aggregate_distributed_equilibrium_2000 EXECUTABLE aggregate_distributed_equilibrium
                     LABELS mpi TIMEOUT 1200 MPI_RANKS 2 ARGS "--gtest_filter=*TwoThousand*")
# Multigrid CG iterations of Newton's solve against the pack size (scaling model; label bench).
pscreep_add_test(NAME aggregate_bench_distributed_amg SOURCES bench_distributed_amg.cc LIBS pscreep_aggregate_dem
                 LABELS bench mpi TIMEOUT 3600 OWN_MAIN MPI_RANKS 2)
# The creep with its equilibria over two MPI ranks against one rank and one process; checkpoints
# moved between rank counts.
pscreep_add_test(NAME aggregate_distributed_creep SOURCES test_distributed_creep.cc LIBS pscreep_aggregate_dem
                 LABELS mpi TIMEOUT 300 OWN_MAIN MPI_RANKS 2)
# `mpirun -np 2` and `-np 3 pscreep aggregate`: the same outputs (preparation, compaction, creep,
# a resume on another count); the 2000-sphere case is heavy. Each run starts its own mpirun, so
# the test asks ctest for 3 processors (it then runs alone on a 2-core machine).
pscreep_add_test(NAME aggregate_rank_independence SOURCES test_rank_independence.cc LIBS pscreep_common
                 LABELS mpi cli TIMEOUT 600 ARGS "--gtest_filter=-*TwoThousand*")
add_dependencies(aggregate_rank_independence pscreep)
pscreep_add_test_run(NAME aggregate_rank_independence_2000 EXECUTABLE aggregate_rank_independence
                     LABELS heavy mpi TIMEOUT 1200 ARGS "--gtest_filter=*TwoThousand*")
set_tests_properties(aggregate_rank_independence aggregate_rank_independence_2000 PROPERTIES PROCESSORS 3)
