// The output contract: atomic files, HDF5 datasets with units, provenance attributes.
#include "../../common/input_error.h"
#include "../../common/run_directory.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
