// The output contract: atomic files, HDF5 datasets with units, provenance attributes.
#include "../../common/hdf5_checksum.h"
#include "../../common/input_error.h"
#include "../../common/run_directory.h"
#include "../../common/run_manifest.h"
#include "../../common/test_hooks.h"
#include "../cli_helpers.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace pscreep;
namespace fs = std::filesystem;

TEST(RunDirectory, WritesTheThreeFiles)
{
  fs::remove_all("rd_test");
  RunDirectory out("rd_test/sub", "test");
  dealii::ParameterHandler prm;
  prm.declare_entry("X", "1", dealii::Patterns::Double());
  out.write_parameters(prm);
  out.write_summary({{"answer", 42.}});
  out.write_results([](HDF5File &h5) {
    h5.write("/time_series/time", {0., 1., 2.}, "s");
    h5.write_matrix("/profiles/p", {1., 2., 3., 4., 5., 6.}, 2, 3, "Pa");
  });
  EXPECT_TRUE(fs::exists("rd_test/sub/parameters.prm"));
  EXPECT_FALSE(fs::exists("rd_test/sub/results.h5.tmp"));
  const auto summary = nlohmann::json::parse(std::ifstream("rd_test/sub/summary.json"));
  EXPECT_EQ(summary["answer"], 42.);
  EXPECT_EQ(summary["command"], "test");
  EXPECT_TRUE(summary.contains("code_version"));

  HDF5File h5("rd_test/sub/results.h5", HDF5File::Mode::read_only);
  EXPECT_EQ(h5.read("/time_series/time"), (std::vector<double>{0., 1., 2.}));
  EXPECT_EQ(h5.read_attribute("/time_series/time", "units"), "s");
  std::size_t rows, cols;
  EXPECT_EQ(h5.read_matrix("/profiles/p", rows, cols)[5], 6.);
  EXPECT_EQ(rows, 2u);
  EXPECT_EQ(cols, 3u);
  EXPECT_NE(h5.read_attribute("/", "parameters").find("X"), std::string::npos);
  EXPECT_FALSE(h5.exists("/nothing/here"));
}

TEST(RunDirectory, AFailedWriteKeepsTheGoodFile)
{
  fs::remove_all("rd_keep");
  RunDirectory out("rd_keep", "test");
  out.write_results([](HDF5File &h5) { h5.write("/a", {1.}, "m"); });
  EXPECT_THROW(out.write_results([](HDF5File &h5) {
    h5.write("/a", {2.}, "m");
    throw std::runtime_error("crash while writing");
  }),
               std::runtime_error);
  HDF5File h5("rd_keep/results.h5", HDF5File::Mode::read_only);
  EXPECT_EQ(h5.read("/a")[0], 1.);
}

TEST(RunDirectory, UnwritableDirectoryIsAnInputError)
{
  std::ofstream("rd_file") << "x";
  EXPECT_THROW(RunDirectory("rd_file/sub", "test"), InputError);
}

// A run rejected for bad input after it opened its directory puts back every file it
// replaced or added; a run that ends keeps its files.
TEST(RunDirectory, UndoAfterBadInputRestoresTheDirectory)
{
  fs::remove_all("rd_undo");
  fs::create_directories("rd_undo");
  std::ofstream("rd_undo/summary.json") << "old summary";
  std::ofstream("rd_undo/parameters.prm") << "old parameters";
  {
    RunDirectory out("rd_undo", "test");
    dealii::ParameterHandler prm;
    prm.declare_entry("X", "1", dealii::Patterns::Double());
    out.write_parameters(prm);
    out.write_results([](HDF5File &h5) { h5.write("/a", {1.}, "m"); });
  }
  undo_run_directory_changes();
  EXPECT_EQ(std::distance(fs::directory_iterator("rd_undo"), fs::directory_iterator()), 2);
  std::ostringstream s;
  s << std::ifstream("rd_undo/parameters.prm").rdbuf();
  EXPECT_EQ(s.str(), "old parameters");

  fs::remove_all("rd_new");
  {
    RunDirectory out("rd_new", "test");
    out.write_summary({{"x", 1.}});
  }
  undo_run_directory_changes();
  EXPECT_FALSE(fs::exists("rd_new")) << "a directory the rejected run created is removed";

  {
    RunDirectory out("rd_undo", "test");
    out.write_summary({{"x", 1.}});
  }
  keep_run_directory_changes();
  for (const auto &e : fs::directory_iterator("rd_undo"))
    EXPECT_NE(e.path().filename().string().rfind(".pscreep-undo", 0), 0u) << e.path() << ": the journal is kept";
  EXPECT_NE(nlohmann::json::parse(std::ifstream("rd_undo/summary.json"))["x"], nullptr);
}

TEST(RunDirectory, NonFiniteResultsAreErrors)
{
  fs::remove_all("rd_nan");
  RunDirectory out("rd_nan", "test");
  EXPECT_THROW(out.write_summary({{"a", {{"b", std::nan("")}}}}), ConvergenceError);
  EXPECT_THROW(out.write_summary({{"a", {1., HUGE_VAL}}}), ConvergenceError);
  EXPECT_FALSE(fs::exists("rd_nan/summary.json"));
  out.write_summary({{"not_reached", nullptr}});  // an explicit null is a documented "none"
  keep_run_directory_changes();
}

// The kill hook of the restart tests comes from the environment only, never from a parameter.
TEST(TestHooks, KillAfterStepsIsAnEnvironmentVariable)
{
  unsetenv("PSCREEP_TEST_KILL_AFTER_STEPS");
  EXPECT_EQ(test_kill_after_steps(), 0u);
  setenv("PSCREEP_TEST_KILL_AFTER_STEPS", "12", 1);
  EXPECT_EQ(test_kill_after_steps(), 12u);
  setenv("PSCREEP_TEST_KILL_AFTER_STEPS", "12x", 1);
  EXPECT_THROW(test_kill_after_steps(), InputError);
  unsetenv("PSCREEP_TEST_KILL_AFTER_STEPS");
}

// Files read back carry a checksum of their content: one flipped bit is found.
TEST(RunDirectory, ResultsCarryAContentChecksum)
{
  fs::remove_all("rd_sum");
  RunDirectory out("rd_sum", "test");
  out.write_results([](HDF5File &h5) { h5.write("/a", std::vector<double>(1000, 1.25), "m"); });
  keep_run_directory_changes();
  EXPECT_NO_THROW(verify_hdf5_content_checksum("rd_sum/results.h5", "results"));
  std::string bytes;
  {
    std::ifstream in("rd_sum/results.h5", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    bytes = s.str();
  }
  const std::size_t at = bytes.find(std::string("\x00\x00\x00\x00\x00\x00\xf4\x3f", 8));  // 1.25
  ASSERT_NE(at, std::string::npos);
  bytes[at + 6] ^= 0x01;
  std::ofstream("rd_sum/flipped.h5", std::ios::binary) << bytes;
  EXPECT_THROW(verify_hdf5_content_checksum("rd_sum/flipped.h5", "flipped"), InputError);
  {
    HDF5File plain("rd_sum/plain.h5", HDF5File::Mode::create);
  }
  EXPECT_THROW(verify_hdf5_content_checksum("rd_sum/plain.h5", "plain"), InputError);
}

// A killed run leaves <name>.tmp files behind: the next run that opens the directory removes
// them (they are incomplete by definition); everything else stays.
TEST(RunDirectory, TemporaryFilesOfAKilledRunAreRemoved)
{
  fs::remove_all("rd_tmp");
  fs::create_directories("rd_tmp");
  std::ofstream("rd_tmp/evolution_profile_0.vtu.tmp") << "partial";
  std::ofstream("rd_tmp/checkpoint.h5") << "kept";
  // The user's files are not a run's leftovers: a notes.tmp, a folder named like the journal.
  std::ofstream("rd_tmp/notes.tmp") << "mine";
  fs::create_directories("rd_tmp/.pscreep-undo");
  std::ofstream("rd_tmp/.pscreep-undo/mine.txt") << "mine";
  fs::create_directories("rd_tmp/.pscreep-undo-99999");  // a killed run's journal
  std::ofstream("rd_tmp/.pscreep-undo-99999/.pscreep-journal") << "undo journal";
  {
    RunDirectory out("rd_tmp", "test");
  }
  keep_run_directory_changes();
  EXPECT_FALSE(fs::exists("rd_tmp/evolution_profile_0.vtu.tmp"));
  EXPECT_TRUE(fs::exists("rd_tmp/checkpoint.h5"));
  EXPECT_TRUE(fs::exists("rd_tmp/notes.tmp"));
  EXPECT_TRUE(fs::exists("rd_tmp/.pscreep-undo/mine.txt"));
  EXPECT_FALSE(fs::exists("rd_tmp/.pscreep-undo-99999"));
}

namespace
{
  using pscreep_test::snapshot;
  std::string text_of(const std::string &path) { return pscreep_test::slurp(path); }

  RunClaim claim_of(double x, bool overwrite = false, std::vector<std::string> kept = {})
  {
    RunClaim c;
    c.parameters = {{"Section", {{"X", std::to_string(x)}}}};
    c.overwrite = overwrite;
    c.kept = std::move(kept);
    return c;
  }

  // A finished run of `command` with X = x: its three files and a cached case in cases/.
  void finished_run(const std::string &dir, const std::string &command, double x)
  {
    {
      RunDirectory out(dir, command, claim_of(x, false, {"cases/"}));
      out.write_summary({{"x", x}});
      fs::create_directories(dir + "/cases");
      std::ofstream(dir + "/cases/c.h5") << "case of " << x;
      std::ofstream(dir + "/snapshot_" + std::to_string(int(x)) + ".h5") << "snapshot";
    }
    keep_run_directory_changes(RunEnd::finished);
  }
}  // namespace

// One directory, one run: another command, other parameters or files no manifest names are
// refused (nothing touched); --overwrite removes only the earlier run's files.
TEST(RunDirectory, AnotherRunIsRefusedUnlessOverwrite)
{
  fs::remove_all("rd_one");
  finished_run("rd_one", "aggregate", 1.);
  const auto manifest = read_manifest("rd_one");
  ASSERT_TRUE(manifest);
  EXPECT_EQ(manifest->state, "finished");
  EXPECT_EQ(manifest->entries, (std::vector<std::string>{"cases/", "cases/c.h5", "snapshot_1.h5", "summary.json"}));

  std::ofstream("rd_one/notes.txt") << "mine";
  const std::string summary = text_of("rd_one/summary.json");
  try
    {
      RunDirectory out("rd_one", "chain", claim_of(1.));
      FAIL() << "another command was accepted";
    }
  catch (const InputError &e)
    {
      const std::string m = e.what();
      EXPECT_NE(m.find("a finished run of 'pscreep aggregate'"), std::string::npos) << m;
      EXPECT_NE(m.find("'notes.txt'"), std::string::npos) << m;
      EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
    }
  undo_run_directory_changes();
  EXPECT_EQ(text_of("rd_one/summary.json"), summary);
  fs::remove("rd_one/notes.txt");

  try
    {
      RunDirectory out("rd_one", "aggregate", claim_of(2.));
      FAIL() << "other parameters were accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Section/X = 1.000000 there, 2.000000 here"), std::string::npos) << e.what();
    }
  undo_run_directory_changes();

  // --overwrite: the earlier run's files go (but the kept cache), a user's file stays.
  std::ofstream("rd_one/notes.txt") << "mine";
  {
    RunDirectory out("rd_one", "chain", claim_of(2., true, {"cases/"}));
    EXPECT_FALSE(fs::exists("rd_one/summary.json"));
    EXPECT_FALSE(fs::exists("rd_one/snapshot_1.h5"));
    EXPECT_TRUE(fs::exists("rd_one/cases/c.h5"));
    out.write_summary({{"y", 1.}});
  }
  keep_run_directory_changes();
  EXPECT_EQ(text_of("rd_one/notes.txt"), "mine");
  const auto now = read_manifest("rd_one");
  ASSERT_TRUE(now);
  EXPECT_EQ(now->command, "chain");
  EXPECT_EQ(std::count(now->entries.begin(), now->entries.end(), "notes.txt"), 0) << "a user's file is not the run's";

  // The same run again is a rerun: it replaces the earlier run's files.
  fs::remove_all("rd_one");
  finished_run("rd_one", "aggregate", 3.);
  std::ofstream("rd_one/snapshot_9.h5") << "x";
  EXPECT_THROW(RunDirectory("rd_one", "aggregate", claim_of(3.)), InputError) << "snapshot_9.h5 is no run's";
  undo_run_directory_changes();
  fs::remove("rd_one/snapshot_9.h5");
  {
    RunDirectory out("rd_one", "aggregate", claim_of(3., false, {"cases/"}));
    EXPECT_FALSE(fs::exists("rd_one/snapshot_3.h5"));
  }
  keep_run_directory_changes();
}

// A run that fails where a finished run was puts that run back byte for byte, sub-directories
// included; where none was, its files stay (a checkpoint to resume from).
TEST(RunDirectory, AFailedRunLeavesTheFinishedRunAsItWas)
{
  fs::remove_all("rd_fail");
  finished_run("rd_fail", "aggregate", 1.);
  const auto before = snapshot("rd_fail");
  {
    RunDirectory out("rd_fail", "aggregate", claim_of(1., false, {"cases/"}));
    std::ofstream("rd_fail/cases/c.h5.tmp") << "a new case";  // pscreep replaces through a rename
    fs::rename("rd_fail/cases/c.h5.tmp", "rd_fail/cases/c.h5");
    std::ofstream("rd_fail/cases/d.h5") << "another";
    out.write_summary({{"x", 2.}});
    std::ofstream("rd_fail/checkpoint.h5") << "checkpoint";
  }
  keep_run_directory_changes(RunEnd::failed);
  EXPECT_TRUE(snapshot("rd_fail") == before);
  EXPECT_EQ(read_manifest("rd_fail")->state, "finished");

  fs::remove_all("rd_fail_new");
  {
    RunDirectory out("rd_fail_new", "aggregate", claim_of(1.));
    std::ofstream("rd_fail_new/checkpoint.h5") << "checkpoint";
  }
  keep_run_directory_changes(RunEnd::failed);
  EXPECT_TRUE(fs::exists("rd_fail_new/checkpoint.h5"));
  EXPECT_EQ(read_manifest("rd_fail_new")->state, "failed");
  EXPECT_EQ(read_manifest("rd_fail_new")->entries, (std::vector<std::string>{"checkpoint.h5"}));

  // Bad input found late: files written in sub-directories go too.
  {
    RunDirectory out("rd_fail", "aggregate", claim_of(1., false, {"cases/"}));
    fs::create_directories("rd_fail/cases/deeper");
    std::ofstream("rd_fail/cases/deeper/e.h5") << "e";
  }
  undo_run_directory_changes();
  EXPECT_TRUE(snapshot("rd_fail") == before);
  EXPECT_FALSE(fs::exists("rd_fail/cases/deeper"));
}

// A run killed while it replaced a finished run (its journal left behind): the next run that
// opens the directory first puts the finished run back. A killed run in an empty directory:
// its files are that run's for the next one.
TEST(RunDirectory, AKilledRunIsSettledByTheNextOne)
{
  fs::remove_all("rd_kill");
  finished_run("rd_kill", "aggregate", 1.);
  const auto before = snapshot("rd_kill");
  const fs::path journal = "rd_kill/.pscreep-undo-999999";
  fs::create_directories(journal / "cases");
  std::ofstream(journal / ".pscreep-journal") << "undo journal of a pscreep run\nheld a finished run\n";
  for (const char *f : {"summary.json", "cases/c.h5", "snapshot_1.h5"})
    fs::create_hard_link(fs::path("rd_kill") / f, journal / f);
  fs::remove("rd_kill/summary.json");
  std::ofstream("rd_kill/cases/c.h5.new") << "half";
  fs::rename("rd_kill/cases/c.h5.new", "rd_kill/cases/c.h5");
  std::ofstream("rd_kill/checkpoint.h5") << "the killed run's";
  {
    RunDirectory out("rd_kill", "aggregate");
  }
  keep_run_directory_changes();
  EXPECT_TRUE(snapshot("rd_kill") == before);

  fs::remove_all("rd_kill_new");
  fs::create_directories("rd_kill_new/.pscreep-undo-999999");
  std::ofstream("rd_kill_new/.pscreep-undo-999999/.pscreep-journal") << "undo journal of a pscreep run\n";
  write_manifest("rd_kill_new",
                 {"aggregate", fnv1a_hex(claim_of(1.).parameters.dump()), "running", claim_of(1.).parameters, {}});
  std::ofstream("rd_kill_new/checkpoint.h5") << "the killed run's";
  EXPECT_NO_THROW(RunDirectory("rd_kill_new", "aggregate", claim_of(1.))) << "the same run may start again";
  undo_run_directory_changes();
  EXPECT_EQ(read_manifest("rd_kill_new")->state, "interrupted");
  EXPECT_EQ(read_manifest("rd_kill_new")->entries, (std::vector<std::string>{"checkpoint.h5"}));
}
