// The output contract: atomic files, HDF5 datasets with units, provenance attributes.
#include "../../common/hdf5_checksum.h"
#include "../../common/input_error.h"
#include "../../common/run_directory.h"
#include "../../common/test_hooks.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
