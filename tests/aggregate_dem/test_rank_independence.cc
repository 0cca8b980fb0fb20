// `mpirun -np P pscreep aggregate` gives the same outputs for P = 2 and 3 (docs/distributed.md,
// "Bitwise the same solve on any number of ranks"): a preparation from a loose cloud (jamming
// and load cycles: it rearranges), its dry compaction, a creep of the prepared pack, and a creep
// killed on 2 ranks and resumed on 3; the triaxial and oedometric paths. Every file is compared (HDF5 datasets bitwise), summary.json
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

  /// Preparation and compaction of `spheres` spheres (and the `extra` settings) on 2 and 3
  /// ranks: the same outputs, in ranks_prepare<P>_<tag><spheres>.
  void expect_same_preparation(unsigned int spheres, const std::string &pressures, const std::string &extra = "",
                               const std::string &tag = "")
  {
    const std::string prepare = pscreep_test::example("pack_240.prm") +
                                " --set 'Pack/Number of spheres=" + std::to_string(spheres) +
                                "' --set 'Compaction/Pressures=" + pressures + "'" + extra;
    const std::string two = "ranks_prepare2_" + tag + std::to_string(spheres),
                      three = "ranks_prepare3_" + tag + std::to_string(spheres);
    ASSERT_EQ(on_ranks(2, prepare, two), 0);
    ASSERT_EQ(on_ranks(3, prepare, three), 0);
    pscreep_test::expect_same_outputs(two, three, per_run);
  }

  /// The creep of <prepared>/prepared_pack.h5 (6 steps, and the `extra` settings) on 2 and 3
  /// ranks, into <out>2 and <out>3: the same outputs. Returns the creep's arguments.
  std::string expect_same_creep(const std::string &prepared, const std::string &out, const std::string &extra = "")
  {
    const std::string creep = pscreep_test::example("creep_3d_873K_80MPa_fast.prm") +
                              " --set 'Pack/Prepared pack file=" + prepared + "/prepared_pack.h5'" +
                              " --set 'Creep/Maximum number of steps=6'" + extra;
    if (on_ranks(2, creep, out + "2") == 0 && on_ranks(3, creep, out + "3") == 0)
      pscreep_test::expect_same_outputs(out + "2", out + "3", per_run);
    return creep;
  }

  bool have_mpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }
}  // namespace

TEST(RankIndependence, PreparationCompactionAndCreepOnTwoAndThreeRanks)
{
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  expect_same_preparation(250, "0, 40e6, 80e6, 120e6");
  // The creep of that prepared pack, and the same creep killed after 3 steps on 2 ranks and
  // resumed on 3.
  const std::string creep =
    expect_same_creep("ranks_prepare2_250", "ranks_creep", " --set 'Creep/Checkpoint interval=3'");
  fs::remove_all("ranks_creep_killed");
  const auto killed = pscreep_test::run_pscreep("aggregate " + creep + " --output ranks_creep_killed",
                                                mpirun(2, "PSCREEP_TEST_KILL_AFTER_STEPS=3"), "ranks_creep_killed");
  ASSERT_NE(killed.status, 0);
  ASSERT_TRUE(fs::exists("ranks_creep_killed/checkpoint.h5"));
  const auto resumed =
    pscreep_test::run_pscreep("aggregate --resume ranks_creep_killed", mpirun(3), "ranks_creep_resumed");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  pscreep_test::expect_same_outputs("ranks_creep2", "ranks_creep_killed", per_run);
  // The triaxial path: lateral solves around the secant iteration on L_z.
  expect_same_creep("ranks_prepare2_250", "ranks_triaxial_creep",
                    " --set 'Loading/Path=triaxial' --set 'Loading/Axial stress ratio=1.02'");
  EXPECT_NE(pscreep_test::slurp("ranks_triaxial_creep3/summary.json").find("\"triaxial\""), std::string::npos);
}

TEST(RankIndependence, TwoThousandSpheresOnTwoAndThreeRanks)
{
  // The case of a rearranging 2000-sphere preparation and compaction to 80 MPa (heavy: about
  // 20 s on 2 ranks and 55 s on 3 of 2 cores).
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  expect_same_preparation(2000, "0, 80e6");
}

TEST(RankIndependence, APeriodicCellOnTwoAndThreeRanks)
{
  // Ghosts through the x faces and the box terms of the pairs through a face.
  if (!have_mpirun()) GTEST_SKIP() << "no mpirun";
  expect_same_preparation(250, "0, 80e6", " --set 'Pack/Boundary=periodic'", "periodic_");
  expect_same_creep("ranks_prepare2_periodic_250", "ranks_periodic_creep");
  EXPECT_NE(pscreep_test::slurp("ranks_periodic_creep3/summary.json").find("\"periodic\""), std::string::npos);
  // The oedometric path in the cell: the box row of the axial length alone.
  expect_same_creep("ranks_prepare2_periodic_250", "ranks_periodic_oedometric_creep",
                    " --set 'Loading/Path=oedometric'");
  EXPECT_NE(pscreep_test::slurp("ranks_periodic_oedometric_creep3/summary.json").find("\"K0\""), std::string::npos);
}
