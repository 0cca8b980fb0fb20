// `mpirun -np P pscreep aggregate` gives the same outputs for P = 2 and 3 (docs/distributed.md,
// "Bitwise the same solve on any number of ranks"): a preparation from a loose cloud (jamming
// and load cycles: it rearranges), its dry compaction, a creep of the prepared pack, and a creep
// killed on 2 ranks and resumed on 3. Every file is compared (HDF5 datasets bitwise), summary.json
// without its timings and the solver's per-rank communication counts.
#include "../cli_helpers.h"
#include "../same_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace
{
  const std::set<std::string> per_run = {"seconds",       "finished_utc",      "mpi_ranks", "communication_compaction",
                                         "communication", "prepared_pack_file"};

  /// The command-line prefix of a run on `ranks` ranks, with `environment` (VAR=value ...).
  std::string mpirun(unsigned int ranks, const std::string &environment = "")
  {
    return environment + " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 " +
           "mpirun --oversubscribe -np " + std::to_string(ranks) + " ";
  }

  /// `pscreep aggregate <args> --output <out>` on `ranks` ranks; its exit status.
  int on_ranks(unsigned int ranks, const std::string &args, const std::string &out)
  {
    fs::remove_all(out);
    const auto r = pscreep_test::run_pscreep("aggregate " + args + " --output " + out, mpirun(ranks), out);
    if (r.status != 0) ADD_FAILURE() << out << ": " << r.err;
    return r.status;
  }

  /// Preparation and compaction of `spheres` spheres on 2 and 3 ranks: the same outputs.
  void expect_same_preparation(unsigned int spheres, const std::string &pressures)
  {
    const std::string prepare = pscreep_test::example("pack_240.prm") +
                                " --set 'Pack/Number of spheres=" + std::to_string(spheres) +
                                "' --set 'Compaction/Pressures=" + pressures + "'";
    const std::string two = "ranks_prepare2_" + std::to_string(spheres),
                      three = "ranks_prepare3_" + std::to_string(spheres);
    ASSERT_EQ(on_ranks(2, prepare, two), 0);
    ASSERT_EQ(on_ranks(3, prepare, three), 0);
    pscreep_test::expect_same_outputs(two, three, per_run);
  }

  bool have_mpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }
}  // namespace

TEST(RankIndependence, PreparationCompactionAndCreepOnTwoAndThreeRanks)
{
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  expect_same_preparation(250, "0, 40e6, 80e6, 120e6");
  // The creep of that prepared pack, and the same creep killed after 3 steps on 2 ranks and
  // resumed on 3.
  const std::string creep = pscreep_test::example("creep_3d_873K_80MPa_fast.prm") +
                            " --set 'Pack/Prepared pack file=ranks_prepare2_250/prepared_pack.h5'"
                            " --set 'Creep/Maximum number of steps=6' --set 'Creep/Checkpoint interval=3'";
  ASSERT_EQ(on_ranks(2, creep, "ranks_creep2"), 0);
  ASSERT_EQ(on_ranks(3, creep, "ranks_creep3"), 0);
  pscreep_test::expect_same_outputs("ranks_creep2", "ranks_creep3", per_run);
  fs::remove_all("ranks_creep_killed");
  const auto killed = pscreep_test::run_pscreep("aggregate " + creep + " --output ranks_creep_killed",
                                                mpirun(2, "PSCREEP_TEST_KILL_AFTER_STEPS=3"), "ranks_creep_killed");
  ASSERT_NE(killed.status, 0);
  ASSERT_TRUE(fs::exists("ranks_creep_killed/checkpoint.h5"));
  const auto resumed =
    pscreep_test::run_pscreep("aggregate --resume ranks_creep_killed", mpirun(3), "ranks_creep_resumed");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  pscreep_test::expect_same_outputs("ranks_creep2", "ranks_creep_killed", per_run);
}

TEST(RankIndependence, TwoThousandSpheresOnTwoAndThreeRanks)
{
  // The case of a rearranging 2000-sphere preparation and compaction to 80 MPa (heavy: about
  // 20 s on 2 ranks and 55 s on 3 of 2 cores).
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  expect_same_preparation(2000, "0, 80e6");
}

TEST(RankIndependence, APeriodicCellIsRefusedOverSeveralRanksForNow)
{
  // The distributed path has walls only: an input error before anything is written.
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  fs::remove_all("ranks_periodic");
  const auto r = pscreep_test::run_pscreep("aggregate " + pscreep_test::example("pack_240.prm") +
                                             " --set 'Pack/Boundary=periodic' --output ranks_periodic",
                                           mpirun(2), "ranks_periodic");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("one process"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("ranks_periodic/summary.json"));
}
