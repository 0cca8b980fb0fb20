// `pscreep aggregate` end to end on a small pack: prepare + dry compaction writes the
// documented outputs; the saved pack is loaded by a second run and gives the same table;
// bad input fails with one line, exit status 2 and nothing overwritten; a killed creep resumes
// to the uninterrupted run's outputs, file by file, and a resume keeps its promises.
#include "../../common/hdf5_file.h"
#include "../cli_helpers.h"
#include "../same_outputs.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  // `pscreep aggregate <args>`; its stderr in <log>.
  // `environment`: variables set for the run, e.g. the test hook PSCREEP_TEST_KILL_AFTER_STEPS.
  int run_pscreep(const std::string &args, const std::string &log = "cli.log", const std::string &environment = "")
  {
    const auto tag = log.substr(0, log.rfind('.'));
    const auto r = pscreep_test::run_pscreep("aggregate " + args, environment.empty() ? "" : environment + " ", tag);
    std::ofstream(log) << r.err;
    return r.status;
  }
  std::string text(const std::string &path) { return pscreep_test::slurp(path); }
  const std::string example = std::string(PSCREEP_SOURCE_DIR) + "/examples/pack_240.prm";
  const std::string small = " --set 'Pack/Number of spheres=40' --set 'Preparation/Number of cycles=1'";
  // The creep of the 30-sphere pack that KilledCreepResumesToTheSameAnswer prepares.
  const std::string pack30_creep =
    example + " --set 'Aggregate/Task=creep' --set 'Pack/Prepared pack file=cli_pack30/prepared_pack.h5'"
              " --set 'Creep/Stop porosity=0.3' --set 'Creep/Checkpoint interval=5' --set 'Output/Write VTP=false'";

  // The creep `args` run whole into <name>_full, and killed after 12 steps into <name>_killed
  // and resumed: the same output files.
  void expect_killed_run_resumes_to_the_same_outputs(const std::string &args, const std::string &name)
  {
    const std::string full = name + "_full", killed = name + "_killed";
    fs::remove_all(full);
    fs::remove_all(killed);
    ASSERT_EQ(run_pscreep(args + " --output " + full), 0) << text("cli.log");
    EXPECT_NE(run_pscreep(args + " --output " + killed, "killed.log", "PSCREEP_TEST_KILL_AFTER_STEPS=12"), 0);
    ASSERT_TRUE(fs::exists(killed + "/checkpoint.h5"));
    ASSERT_EQ(run_pscreep("--resume " + killed, "resume.log"), 0) << text("resume.log");
    pscreep_test::expect_same_outputs(full, killed, {"seconds", "finished_utc"});
  }
}  // namespace

TEST(AggregateCli, PrepareCompactAndReload)
{
  fs::remove_all("cli_prepare");
  ASSERT_EQ(run_pscreep(example + " --output cli_prepare" + small), 0) << text("cli.log");
  for (const char *f : {"parameters.prm", "summary.json", "results.h5", "prepared_pack.h5", "spheres_prepared.vtp",
                        "contacts_compacted.vtp"})
    EXPECT_TRUE(fs::exists(fs::path("cli_prepare") / f)) << f;
  const auto s = nlohmann::json::parse(text("cli_prepare/summary.json"));
  ASSERT_EQ(s["dry_compaction"].size(), 4u);
  EXPECT_EQ(s["dry_compaction"][0]["contacts"], 0);  // stress-free
  EXPECT_GT(s["dry_compaction"][3]["contacts"], 60);
  EXPECT_LT(s["dry_compaction"][3]["porosity"], s["dry_compaction"][1]["porosity"]);
  // The box residual (<= 1e-6 N) over 3 L^2 and the sphere residuals on the walls bound
  // |p - p_c| by ~1e-6 p_c here.
  EXPECT_NEAR(s["dry_compaction"][2]["pressure"].get<double>(), 80e6, 1e-6 * 80e6);

  // A second run from the saved pack reproduces the table bitwise.
  fs::remove_all("cli_reload");
  // Two threads: the run really gets them (main's one-thread default is raised), same table.
  ASSERT_EQ(run_pscreep(example + " --output cli_reload --set 'Pack/Prepared pack file=cli_prepare/prepared_pack.h5'"
                                  " --set 'Equilibrium/Threads=2'"),
            0)
    << text("cli.log");
  const auto r = nlohmann::json::parse(text("cli_reload/summary.json"));
  EXPECT_EQ(r["threads"], 2);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r["dry_compaction"][k]["porosity"], s["dry_compaction"][k]["porosity"]);
}

TEST(AggregateCli, BadInputNothingOverwritten)
{
  fs::create_directories("cli_bad");
  std::ofstream("cli_bad/summary.json") << "keep me";
  for (const std::string set : {"Pack/Number of spheres=0", "Pack/Radius standard deviation=40e-6",
                                "Pack/Initial porosity=0.3", "Compaction/Pressures=0, -40e6",
                                "Preparation/Maximum pressure=-1", "Pack/Prepared pack file=cli_bad/summary.json",
                                "Compaction/Initial strain=0.5", "Compaction/Initial strain=1e-4"})
    {
      EXPECT_EQ(run_pscreep(example + small + " --output cli_bad --set '" + set + "'", "bad.log"), 2) << set;
      const std::string log = text("bad.log");
      EXPECT_NE(log.find("error"), std::string::npos) << log;
      EXPECT_EQ(log.find("no input file"), std::string::npos) << log;
      std::cout << log;
      EXPECT_EQ(text("cli_bad/summary.json"), "keep me") << set;
    }
}

// A creep run killed with SIGKILL part-way and resumed with --resume gives the same time
// series and final state as an uninterrupted run, bitwise (one thread; every stage solves
// from the last accepted state, which the checkpoint stores exactly).
TEST(AggregateCli, KilledCreepResumesToTheSameAnswer)
{
  fs::remove_all("cli_pack30");
  ASSERT_EQ(run_pscreep(example +
                        " --output cli_pack30 --set 'Pack/Number of spheres=30' --set 'Preparation/Number of cycles=1'"
                        " --set 'Compaction/Pressures=0'"),
            0)
    << text("cli.log");
  const std::string &creep = pack30_creep;
  fs::remove_all("cli_creep_full");
  fs::remove_all("cli_creep_killed");
  ASSERT_EQ(run_pscreep(creep + " --output cli_creep_full"), 0) << text("cli.log");
  const int killed =
    run_pscreep(creep + " --output cli_creep_killed", "killed.log", "PSCREEP_TEST_KILL_AFTER_STEPS=12");
  EXPECT_NE(killed, 0);  // killed by the signal: no normal exit
  ASSERT_TRUE(fs::exists("cli_creep_killed/checkpoint.h5"));
  EXPECT_FALSE(fs::exists("cli_creep_killed/summary.json"));
  ASSERT_EQ(run_pscreep("--resume cli_creep_killed", "resume.log"), 0) << text("resume.log");
  EXPECT_NE(text("resume.log").find("resuming"), std::string::npos);

  const pscreep::HDF5File a("cli_creep_full/results.h5", pscreep::HDF5File::Mode::read_only);
  const pscreep::HDF5File b("cli_creep_killed/results.h5", pscreep::HDF5File::Mode::read_only);
  for (const char *c : {"time", "strain", "porosity", "box_x", "box_y", "box_z", "strain_x", "strain_y",
                        "volumetric_strain", "time_step", "equilibrium_iterations", "contacts", "new_contacts",
                        "grain_grain/N_mean", "grain_wall/a_mean", "p_x"})
    EXPECT_EQ(a.read(std::string("/time_series/") + c), b.read(std::string("/time_series/") + c)) << c;
  EXPECT_GT(a.read("/time_series/time").size(), 13u);
  std::size_t r1, c1, r2, c2;
  EXPECT_EQ(a.read_matrix("/final/position", r1, c1), b.read_matrix("/final/position", r2, c2));
  EXPECT_EQ(a.read("/final/memory/dissolved"), b.read("/final/memory/dissolved"));
  const auto s1 = nlohmann::json::parse(text("cli_creep_full/summary.json"));
  const auto s2 = nlohmann::json::parse(text("cli_creep_killed/summary.json"));
  EXPECT_EQ(s1["time_at_porosity"], s2["time_at_porosity"]);
  // The work counters continue across the resume (the checkpoint holds them).
  for (const char *k : {"steps", "rejected_steps", "equilibrium_iterations", "new_contacts", "factorizations",
                        "stages_converged_by_chord_steps", "stages_finished_by_newton",
                        "stages_converged_with_local_corrections", "local_corrections"})
    EXPECT_EQ(s1[k], s2[k]) << k;
  EXPECT_GT(s1["factorizations"].get<long>(), 0);
  EXPECT_GT(s1["local_corrections"].get<long>(), 0);  // the resumed stages include local corrections
}

// A creep that prepares its own pack, killed and resumed: every output file is the
// uninterrupted run's (snapshot_initial.h5 and its VTP are not rewritten from the resumed
// state; results.h5 keeps its `parameters`, summary.json its `preparation`).
TEST(AggregateCli, KilledCreepWithItsPreparationResumesToTheSameOutputs)
{
  const std::string creep = example + " --set 'Aggregate/Task=creep' --set 'Pack/Number of spheres=30'"
                                      " --set 'Preparation/Number of cycles=1' --set 'Creep/Stop porosity=0.3'"
                                      " --set 'Creep/Checkpoint interval=5'";
  expect_killed_run_resumes_to_the_same_outputs(creep, "cli_prep_creep");
  if (HasFatalFailure()) return;
  const auto s = nlohmann::json::parse(text("cli_prep_creep_killed/summary.json"));
  EXPECT_TRUE(s.contains("preparation"));
  const pscreep::HDF5File h5("cli_prep_creep_killed/results.h5", pscreep::HDF5File::Mode::read_only);
  EXPECT_NE(h5.read_attribute("/", "parameters").find("Stop porosity"), std::string::npos);
  EXPECT_NE(text("cli_prep_creep_killed/parameters.prm").find("# Resumed"), std::string::npos);
}

// A periodic cell end to end: it prepares, creeps, is killed and resumes to the uninterrupted
// run's outputs file by file; summary.json says so, the cell's edges and the images of the
// spheres that cross a face are in the VTP files, and the virial stress stays at p_c.
TEST(AggregateCli, APeriodicCellCreepsAndResumesToTheSameOutputs)
{
  const std::string creep = example + " --set 'Aggregate/Task=creep' --set 'Pack/Number of spheres=80'"
                                      " --set 'Pack/Boundary=periodic' --set 'Preparation/Number of cycles=1'"
                                      " --set 'Creep/Stop strain=0.03' --set 'Creep/Checkpoint interval=5'";
  expect_killed_run_resumes_to_the_same_outputs(creep, "cli_periodic");
  if (HasFatalFailure()) return;
  const auto s = nlohmann::json::parse(text("cli_periodic_full/summary.json"));
  EXPECT_EQ(s["boundary"], "periodic");
  EXPECT_EQ(s["final"]["grain_wall_contacts"], 0);
  EXPECT_NEAR(s["final"]["pressure"].get<double>(), 80e6, 1e-4 * 80e6);
  EXPECT_GT(s["steps"].get<int>(), 12);
  const std::string cell = text("cli_periodic_full/cell_final.vtp");
  EXPECT_NE(cell.find("NumberOfLines=\"12\""), std::string::npos);
  const std::string spheres = text("cli_periodic_full/spheres_final.vtp");
  EXPECT_NE(spheres.find("Name=\"image\""), std::string::npos);
  EXPECT_EQ(spheres.find("NumberOfPoints=\"80\""), std::string::npos);  // images added to the 80 centres
}

// --resume continues the run with its own parameters: another parameter, an input file or a
// checkpoint of another run is refused (exit 2, the directory unchanged); a finished run is
// not run again; a continuation is recorded in parameters.prm with its step.
TEST(AggregateCli, ResumeKeepsItsPromises)
{
  ASSERT_TRUE(fs::exists("cli_creep_full/summary.json"));  // from KilledCreepResumesToTheSameAnswer
  ASSERT_TRUE(fs::exists("cli_creep_killed/checkpoint.h5"));
  const auto before = pscreep_test::snapshot("cli_creep_full");
  EXPECT_EQ(run_pscreep("--resume cli_creep_full --set 'Creep/Temperature=823'", "refused.log"), 2);
  EXPECT_NE(text("refused.log").find("'Creep/Temperature' cannot change"), std::string::npos) << text("refused.log");
  EXPECT_EQ(run_pscreep(example + " --resume cli_creep_full", "refused.log"), 2);
  EXPECT_NE(text("refused.log").find("give no input file"), std::string::npos) << text("refused.log");
  EXPECT_EQ(run_pscreep("--resume cli_creep_full", "noop.log"), 0) << text("noop.log");
  EXPECT_NE(text("noop.log").find("nothing to resume"), std::string::npos) << text("noop.log");
  EXPECT_EQ(pscreep_test::snapshot("cli_creep_full"), before);

  // The checkpoint of a run at 823 K swapped into an 873 K run.
  const std::string other =
    pack30_creep + " --set 'Creep/Temperature=823' --set 'Creep/Maximum number of steps=6' --output cli_creep_823";
  fs::remove_all("cli_creep_823");
  ASSERT_EQ(run_pscreep(other), 0) << text("cli.log");
  fs::remove_all("cli_creep_swapped");
  fs::copy("cli_creep_killed", "cli_creep_swapped", fs::copy_options::recursive);
  fs::copy_file("cli_creep_823/checkpoint.h5", "cli_creep_swapped/checkpoint.h5", fs::copy_options::overwrite_existing);
  fs::remove("cli_creep_swapped/summary.json");  // as if killed
  const auto swapped = pscreep_test::snapshot("cli_creep_swapped");
  EXPECT_EQ(run_pscreep("--resume cli_creep_swapped", "refused.log"), 2);
  EXPECT_NE(text("refused.log").find("other parameters"), std::string::npos) << text("refused.log");
  EXPECT_EQ(pscreep_test::snapshot("cli_creep_swapped"), swapped);

  // A continuation: more steps for the run that stopped at its step limit.
  ASSERT_EQ(run_pscreep("--resume cli_creep_823 --set 'Creep/Maximum number of steps=8'", "more.log"), 0)
    << text("more.log");
  EXPECT_EQ(nlohmann::json::parse(text("cli_creep_823/summary.json"))["steps"], 8);
  const std::string prm = text("cli_creep_823/parameters.prm");
  EXPECT_NE(prm.find("# Resumed"), std::string::npos) << prm;
  EXPECT_NE(prm.find("at step 5: Creep/Maximum number of steps = 8 (was 6)"), std::string::npos) << prm;
}

// The 2^3 mirror tiling of the saved 40-sphere pack (docs/aggregate_dem.md): 320 spheres at the
// original's porosity, saved as a prepared pack; copies per axis < 1, without a prepared pack,
// or too many for the memory: exit status 2. (A solve from the tiled pack that rearranges need
// not stay mirror-symmetric: compacted to 40 MPa, this tiling ends 0.065 denser than the
// 40-sphere original, so the equilibrium itself is checked in aggregate_mirror_tiling.)
TEST(AggregateCli, StopPorosityMetAtTheStartStopsCleanly)
{
  // The 30-sphere pack of KilledCreepResumesToTheSameAnswer starts its creep near porosity 0.4:
  // a stop porosity above that ends the run at once, with its reason, and no step.
  ASSERT_TRUE(fs::exists("cli_pack30/prepared_pack.h5"));
  fs::remove_all("cli_creep_met");
  ASSERT_EQ(run_pscreep(example +
                        " --set 'Aggregate/Task=creep' --set 'Pack/Prepared pack file=cli_pack30/prepared_pack.h5'"
                        " --set 'Creep/Stop porosity=0.6' --set 'Output/Write VTP=false' --output cli_creep_met"),
            0)
    << text("cli.log");
  const auto s = nlohmann::json::parse(text("cli_creep_met/summary.json"));
  EXPECT_EQ(s["stop_reason"], "stop porosity already reached at the start");
  EXPECT_EQ(s["steps"].get<long>(), 0);
  EXPECT_DOUBLE_EQ(s["final"]["strain"].get<double>(), 0.);
}

TEST(AggregateCli, MirrorTilingOfTheSavedPack)
{
  ASSERT_TRUE(fs::exists("cli_prepare/prepared_pack.h5"));  // from PrepareCompactAndReload
  const auto s = nlohmann::json::parse(text("cli_prepare/summary.json"));
  const std::string tiled = example + " --set 'Pack/Prepared pack file=cli_prepare/prepared_pack.h5'"
                                      " --set 'Compaction/Pressures=0' --set 'Output/Write VTP=false'";
  fs::remove_all("cli_tiled");
  ASSERT_EQ(run_pscreep(tiled + " --set 'Pack/Mirror copies per axis=2' --output cli_tiled"), 0) << text("cli.log");
  const auto t = nlohmann::json::parse(text("cli_tiled/summary.json"));
  EXPECT_EQ(t["n_spheres"].get<long>(), 8 * s["n_spheres"].get<long>());
  EXPECT_TRUE(fs::equivalent(t["prepared_pack_file"].get<std::string>(), "cli_tiled/prepared_pack.h5"));
  EXPECT_NEAR(t["dry_compaction"][0]["porosity"].get<double>(), s["dry_compaction"][0]["porosity"].get<double>(),
              1e-12);
  EXPECT_EQ(t["dry_compaction"][0]["contacts"], 0);  // exactly stress-free, as the original
  for (const std::string &bad :
       {tiled + " --set 'Pack/Mirror copies per axis=0'", example + small + " --set 'Pack/Mirror copies per axis=2'",
        tiled + " --set 'Pack/Mirror copies per axis=1000'"})
    {
      EXPECT_EQ(run_pscreep(bad + " --output cli_tiled_bad", "bad.log"), 2) << bad;
      const std::string log = text("bad.log");
      EXPECT_NE(log.find("Mirror copies per axis"), std::string::npos) << log;
      EXPECT_FALSE(fs::exists("cli_tiled_bad"));
    }
}

// Under mpirun with two ranks: the dry compaction of a prepared pack over both ranks gives the
// serial table (every rank the same pack, rank 0 writes), its creep the serial run, and its
// checkpoint resumes on one rank; a new pack prepared on two ranks is saved as compacted.
TEST(AggregateCli, TwoRanksCompactAndCreepAPreparedPackAsOneRankDoes)
{
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2";
  fs::remove_all("cli_mpi_pack");
  ASSERT_EQ(run_pscreep(example + " --output cli_mpi_pack --set 'Pack/Number of spheres=120'"
                                  " --set 'Preparation/Number of cycles=1'"),
            0)
    << text("cli.log");
  const auto serial = nlohmann::json::parse(text("cli_mpi_pack/summary.json"));
  fs::remove_all("cli_mpi_two");
  ASSERT_EQ(run_pscreep(example + " --output cli_mpi_two --set 'Pack/Prepared pack file=cli_mpi_pack/prepared_pack.h5'",
                        "cli_mpi.log", mpirun),
            0)
    << text("cli_mpi.log");
  const auto two = nlohmann::json::parse(text("cli_mpi_two/summary.json"));
  EXPECT_EQ(two["mpi_ranks"], 2);
  EXPECT_GT(two["krylov_iterations_compaction"].get<int>(), 0);
  ASSERT_EQ(two["dry_compaction"].size(), 4u);
  for (int k = 1; k < 4; ++k)
    {
      const auto &a = two["dry_compaction"][k], &b = serial["dry_compaction"][k];
      EXPECT_NEAR(a["porosity"].get<double>(), b["porosity"].get<double>(), 1e-8 * b["porosity"].get<double>());
      EXPECT_EQ(a["contacts"], b["contacts"]);
      EXPECT_NEAR(a["pressure"].get<double>(), b["pressure"].get<double>(), 1e-6 * b["pressure"].get<double>());
    }
  // Messages come from rank 0 alone: the mirror tiling's line once, not once per rank.
  fs::remove_all("cli_mpi_tiled");
  ASSERT_EQ(run_pscreep(example +
                          " --output cli_mpi_tiled --set 'Pack/Prepared pack file=cli_mpi_pack/prepared_pack.h5'"
                          " --set 'Pack/Mirror copies per axis=2' --set 'Compaction/Pressures=0'"
                          " --set 'Output/Write VTP=false'",
                        "cli_mpi_tiled.log", mpirun),
            0)
    << text("cli_mpi_tiled.log");
  const std::string tiled_log = text("cli_mpi_tiled.log");
  const std::string tiling_line = "mirror tiling 2^3 of 120 spheres: 960 spheres";
  ASSERT_NE(tiled_log.find(tiling_line), std::string::npos) << tiled_log;
  EXPECT_EQ(tiled_log.find(tiling_line, tiled_log.find(tiling_line) + 1), std::string::npos) << tiled_log;
  // The creep of the prepared pack on two ranks is the serial run's to the force tolerance, and
  // its checkpoint resumes on one rank (docs/distributed.md).
  const std::string creep =
    std::string(PSCREEP_SOURCE_DIR) +
    "/examples/creep_3d_873K_80MPa_fast.prm"
    " --set 'Pack/Prepared pack file=cli_mpi_pack/prepared_pack.h5' --set 'Output/Write VTP=false'"
    " --set 'Creep/Maximum number of steps=6' --set 'Creep/Checkpoint interval=3'";
  fs::remove_all("cli_mpi_creep");
  fs::remove_all("cli_serial_creep");
  ASSERT_EQ(run_pscreep(creep + " --output cli_mpi_creep", "cli_mpi_creep.log", mpirun), 0)
    << text("cli_mpi_creep.log");
  ASSERT_EQ(run_pscreep(creep + " --output cli_serial_creep", "cli_serial_creep.log"), 0)
    << text("cli_serial_creep.log");
  const auto c2 = nlohmann::json::parse(text("cli_mpi_creep/summary.json"));
  const auto c1 = nlohmann::json::parse(text("cli_serial_creep/summary.json"));
  EXPECT_EQ(c2["mpi_ranks"], 2);
  EXPECT_EQ(c2["steps"], 6);
  EXPECT_EQ(c2["rejected_steps"], c1["rejected_steps"]);
  EXPECT_GT(c2["stages_converged_by_newton"].get<long>(), 0);
  // The stages agree to the force tolerance (1e-6 N), which the step-size control feels: seen
  // 1e-6 in t and 2e-5 in the strain (2e-4 after 6 steps) between the two runs.
  for (const auto &[k, tolerance] :
       {std::pair<const char *, double>{"time", 1e-5}, {"porosity", 1e-6}, {"strain", 1e-4}})
    EXPECT_NEAR(c2["final"][k].get<double>(), c1["final"][k].get<double>(), tolerance * c1["final"][k].get<double>())
      << k;
  ASSERT_EQ(run_pscreep("--resume cli_mpi_creep --set 'Creep/Maximum number of steps=8'", "cli_mpi_resume.log"), 0)
    << text("cli_mpi_resume.log");
  EXPECT_NE(text("cli_mpi_resume.log").find("resuming"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text("cli_mpi_creep/summary.json"))["steps"], 8);

  // A new pack prepared on two ranks: the pack it saved is the one it compacted (exactly).
  fs::remove_all("cli_mpi_prep");
  ASSERT_EQ(run_pscreep(example + " --output cli_mpi_prep --set 'Pack/Number of spheres=120' --set 'Preparation/Number "
                                  "of cycles=1' --set 'Output/Write VTP=false'",
                        "cli_mpi_prep.log", mpirun),
            0)
    << text("cli_mpi_prep.log");
  const auto p2 = nlohmann::json::parse(text("cli_mpi_prep/summary.json"));
  EXPECT_EQ(p2["mpi_ranks"], 2);
  EXPECT_GT(p2["preparation"]["flats_assigned"].get<long>(), 0);
  fs::remove_all("cli_mpi_prep_reload");
  ASSERT_EQ(run_pscreep(example +
                        " --output cli_mpi_prep_reload --set 'Pack/Prepared pack file=cli_mpi_prep/prepared_pack.h5'"
                        " --set 'Compaction/Pressures=0' --set 'Output/Write VTP=false'"),
            0)
    << text("cli.log");
  const auto reload = nlohmann::json::parse(text("cli_mpi_prep_reload/summary.json"));
  EXPECT_EQ(reload["dry_compaction"][0]["porosity"], p2["dry_compaction"][0]["porosity"]);
}

// `Contact law/Model` reaches the 3-D model: Hertz's law (the flats carry no load) prepares
// the same pack as Digby's when new contacts have no flat (both are Hertz then), and then
// compacts it more, since the prepared flats no longer stiffen the contacts.
TEST(AggregateCli, TheContactLawOfTheInputIsUsed)
{
  const std::string args = example + small +
                           " --set 'Preparation/New contact flat radius=0' --set 'Output/Write VTP=false'"
                           " --set 'Contact law/Model=";
  for (const char *law : {"digby", "hertz"})
    {
      fs::remove_all(std::string("cli_law_") + law);
      ASSERT_EQ(run_pscreep(args + law + "' --output cli_law_" + law), 0) << text("cli.log");
    }
  const auto d = nlohmann::json::parse(text("cli_law_digby/summary.json"));
  const auto h = nlohmann::json::parse(text("cli_law_hertz/summary.json"));
  EXPECT_EQ(h["contact_law"].get<std::string>().rfind("hertz", 0), 0u) << h["contact_law"];
  EXPECT_EQ(d["contact_law"].get<std::string>().rfind("digby", 0), 0u) << d["contact_law"];
  auto hp = h["preparation"], dp = d["preparation"];
  hp.erase("seconds");
  dp.erase("seconds");
  EXPECT_EQ(hp, dp);
  for (int k = 1; k < 4; ++k)
    EXPECT_LT(h["dry_compaction"][k]["box_side"].get<double>(), d["dry_compaction"][k]["box_side"].get<double>())
      << "at pressure " << k;
  const pscreep::HDF5File results("cli_law_hertz/results.h5", pscreep::HDF5File::Mode::read_only);
  EXPECT_EQ(results.read_attribute("/", "contact_law"), h["contact_law"]);
}

// A creep stage that Newton does not finish within `Stage Newton iterations` is relaxed by
// FIRE, Newton finishing: without local corrections and with a budget of 1 every stage whose
// chord steps stall goes that way, and the creep is the default's to the tolerances (times to
// strain within 1e-4).
TEST(AggregateCli, StagesThatNewtonDoesNotFinishAreRelaxed)
{
  fs::remove_all("cli_stage_pack");
  ASSERT_EQ(run_pscreep(example +
                        " --output cli_stage_pack --set 'Pack/Number of spheres=30' --set 'Preparation/Number of "
                        "cycles=1' --set 'Compaction/Pressures=0' --set 'Output/Write VTP=false'"),
            0)
    << text("cli.log");
  const std::string creep =
    example + " --set 'Aggregate/Task=creep' --set 'Pack/Prepared pack file=cli_stage_pack/prepared_pack.h5'"
              " --set 'Creep/Stop porosity=0.3' --set 'Output/Write VTP=false'";
  for (const char *d : {"cli_stage_default", "cli_stage_relaxed"}) fs::remove_all(d);
  ASSERT_EQ(run_pscreep(creep + " --output cli_stage_default"), 0) << text("cli.log");
  ASSERT_EQ(run_pscreep(creep +
                        " --output cli_stage_relaxed"
                        " --set 'Equilibrium/Local corrections=0' --set 'Equilibrium/Stage Newton iterations=1'"),
            0)
    << text("cli.log");
  const auto a = nlohmann::json::parse(text("cli_stage_default/summary.json"));
  const auto b = nlohmann::json::parse(text("cli_stage_relaxed/summary.json"));
  ASSERT_FALSE(a["time_at_strain"].empty());
  for (auto it = a["time_at_strain"].begin(); it != a["time_at_strain"].end(); ++it)
    EXPECT_NEAR(b["time_at_strain"][it.key()].get<double>() / it.value().get<double>(), 1., 1e-4) << it.key();
  EXPECT_GT(b["stages_finished_by_newton"].get<long>(), 0);
}
