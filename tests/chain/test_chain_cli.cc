// `pscreep chain` end to end: the two examples run and write the output contract; bad input
// gives one clear error line, a non-zero exit status, and leaves earlier results intact.
#include "../../common/hdf5_file.h"
#include "../cli_helpers.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

using pscreep_test::example;
using pscreep_test::run_pscreep;
using pscreep_test::slurp;
using Result = pscreep_test::CliResult;

TEST(ChainCli, OedometricExampleWritesTheContract)
{
  fs::remove_all("cli_oedo");
  const Result r = run_pscreep("chain " + example("chain_oedometric.prm") + " --output cli_oedo");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream("cli_oedo/summary.json"));
  EXPECT_NEAR(j["final_strain"].get<double>(), 0.14, 1e-9);
  for (const char *key : {"0.01", "0.02", "0.05", "0.1", "0.14"})
    EXPECT_TRUE(j["time_at_strain"][key].is_number()) << key;
  EXPECT_LT(j["time_at_strain"]["0.01"].get<double>(), j["time_at_strain"]["0.14"].get<double>());
  EXPECT_DOUBLE_EQ(j["time_at_strain"]["0.14"].get<double>(), j["final_time"].get<double>());
  for (const char *key : {"a", "a0", "N", "delta_u"})
    EXPECT_TRUE(j["final_grain_grain"][key].is_number() && j["final_grain_wall"][key].is_number()) << key;

  pscreep::HDF5File h5("cli_oedo/results.h5", pscreep::HDF5File::Mode::read_only);
  const auto t = h5.read("/time_series/time");
  EXPECT_GT(t.size(), 10u);
  for (const char *f : {"grain_grain", "grain_wall"})
    for (const char *q : {"a", "a0", "N", "delta_u", "rate"})
      {
        const std::string path = std::string("/time_series/") + f + "/" + q;
        EXPECT_EQ(h5.read(path).size(), t.size()) << path;
        EXPECT_FALSE(h5.read_attribute(path, "units").empty()) << path;
      }
  EXPECT_EQ(h5.read_attribute("/time_series/strain", "units"), "1");
  // parameters.prm is complete: re-running from it reproduces the run.
  fs::remove_all("cli_rerun");
  ASSERT_EQ(run_pscreep("chain cli_oedo/parameters.prm --output cli_rerun").status, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream("cli_rerun/summary.json"))["final_time"], j["final_time"]);
}

TEST(ChainCli, IsostaticExampleIsSlowerThanOedometric)
{
  // Same p: the isostatic force 4 r^2 (1-eps)^2 p falls as the chain shortens.
  fs::remove_all("cli_iso");
  fs::remove_all("cli_oedo2");
  ASSERT_EQ(run_pscreep("chain " + example("chain_isostatic.prm") + " --output cli_iso").status, 0);
  ASSERT_EQ(run_pscreep("chain " + example("chain_oedometric.prm") + " --output cli_oedo2").status, 0);
  const auto iso = nlohmann::json::parse(std::ifstream("cli_iso/summary.json"));
  const auto oedo = nlohmann::json::parse(std::ifstream("cli_oedo2/summary.json"));
  EXPECT_GT(iso["final_time"].get<double>(), oedo["final_time"].get<double>());
  const double eps = iso["final_strain"];
  EXPECT_NEAR(iso["final_grain_grain"]["N"].get<double>() / (4. * 40e-6 * 40e-6 * (1 - eps) * (1 - eps) * 80e6), 1.,
              1e-9);
}

TEST(ChainCli, HelpListsParametersWithDefaultsAndUnits)
{
  const Result r = run_pscreep("chain --help");
  EXPECT_EQ(r.status, 0);
  const std::string out = slurp("cli_stdout.txt");
  EXPECT_NE(out.find("Chain/Grain radius = 4e-05"), std::string::npos);
  EXPECT_NE(out.find("[m] Radius"), std::string::npos);
  EXPECT_NE(out.find("Material/Youngs modulus"), std::string::npos);
  EXPECT_NE(out.find("allowed:"), std::string::npos);
}

TEST(ChainCli, BadInputIsOneClearLineAndKeepsResults)
{
  fs::remove_all("cli_keep");
  ASSERT_EQ(run_pscreep("chain " + example("chain_oedometric.prm") + " --output cli_keep").status, 0);
  const std::string good_summary = slurp("cli_keep/summary.json");
  const std::string good_h5 = slurp("cli_keep/results.h5");

  const std::vector<std::pair<std::string, std::string>> cases = {
    {"--set 'Chain/Grain radius=0'", "Chain/Grain radius"},
    {"--set 'Chain/Grain radius=-4e-5'", "Grain radius"},
    {"--set 'Conditions/Temperature=0'", "Conditions/Temperature"},
    {"--set 'Conditions/Film retardation f_r=0'", "Film retardation f_r"},
    {"--set 'Conditions/Pressure=0'", "Conditions/Pressure"},
    {"--set 'Chain/Initial grain-grain flat radius=40e-6'", "Initial grain-grain flat radius"},
    {"--set 'Chain/Initial grain-wall flat radius=50e-6'", "Initial grain-wall flat radius"},
    {"--set 'Time stepping/Relative tolerance=-1e-5'", "Relative tolerance"},
    {"--set 'Time stepping/Relative tolerance=0'", "Relative tolerance"},
    {"--set 'Chain/Grain radus=1'", "Grain radus"},
    {"--set 'Rate law/Coefficients file=/no/such/file.json'", "/no/such/file.json"},
  };
  for (const auto &[args, expected] : cases)
    {
      const Result r = run_pscreep("chain " + example("chain_oedometric.prm") + " " + args + " --output cli_keep");
      EXPECT_NE(r.status, 0) << args;
      EXPECT_NE(r.err.find("error"), std::string::npos) << args << ": " << r.err;
      EXPECT_NE(r.err.find(expected), std::string::npos) << args << ": " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    }
  // an unknown entry in the file, and a missing input file
  std::ofstream("cli_bad.prm") << "subsection Chain\n  set Grain radiuss = 4e-5\nend\n";
  Result r = run_pscreep("chain cli_bad.prm --output cli_keep");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Grain radiuss"), std::string::npos) << r.err;
  r = run_pscreep("chain no_such_input.prm --output cli_keep");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no_such_input.prm"), std::string::npos) << r.err;
  r = run_pscreep("chian x.prm");
  EXPECT_NE(r.status, 0);

  EXPECT_EQ(slurp("cli_keep/summary.json"), good_summary);
  EXPECT_EQ(slurp("cli_keep/results.h5"), good_h5);
}

TEST(ChainCli, ALawFileRunsWithItsFlatGeometryAndRefusesAnother)
{
  // The law fitted with the effective flat: the default input takes its geometry.
  const std::string eff =
    " --set 'Rate law/Coefficients file=" + example("calibrated/quartz_eq7_effective_flat.json") + "'";
  fs::remove_all("cli_eff");
  Result r = run_pscreep("chain " + example("chain_oedometric.prm") + eff + " --output cli_eff");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream("cli_eff/summary.json"));
  EXPECT_NE(j["flat_geometry"].get<std::string>().find("effective flat: elastic flat a0 = 0.69 x"), std::string::npos)
    << j["flat_geometry"];
  // An input geometry that contradicts the law's is one error line (exit status 2), in the chain
  // and in the aggregate (before any pack is made); so is the cap law under the effective flat,
  // and an explicit `Model = cap` under the effective-flat law.
  const std::string other = " --set 'Flat geometry/Model=effective flat' --set 'Flat geometry/Flat fraction=0.5'";
  const std::string cap_law = " --set 'Rate law/Coefficients file=" + example("calibrated/quartz_eq7.json") + "'";
  for (const std::string &cmd :
       {"chain " + example("chain_oedometric.prm") + eff + other,
        "aggregate " + example("creep_3d_873K_80MPa_fast.prm") + eff + other,
        "chain " + example("chain_oedometric.prm") + cap_law + " --set 'Flat geometry/Model=effective flat'",
        // an explicit cap is told from the default (auto) and refused too
        "chain " + example("chain_oedometric.prm") + eff + " --set 'Flat geometry/Model=cap'",
        "aggregate " + example("creep_3d_873K_80MPa_fast.prm") + eff + " --set 'Flat geometry/Model=cap'"})
    {
      fs::remove_all("cli_eff_refused");
      r = run_pscreep(cmd + " --output cli_eff_refused");
      EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
      EXPECT_NE(r.err.find("contradicts the geometry the rate law of"), std::string::npos) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_FALSE(fs::exists("cli_eff_refused")) << cmd;
    }
}

TEST(ChainCli, AStressShapeLawFileRunsOnlyUnderItsModel)
{
  // The shipped effective-flat law with a shape factor: a law file of the form eq7 stress shape.
  nlohmann::json law = nlohmann::json::parse(std::ifstream(example("calibrated/quartz_eq7_effective_flat.json")));
  law["rate_law"] = {{"model", "eq7 stress shape"}, {"alpha", 1.1},        {"beta", 0.05}, {"transition_exponent", 1.},
                     {"hertz_shape_factor", 1.5},   {"shape_exponent", 2.}};
  std::ofstream("cli_shape_law.json") << law.dump(2);
  const std::string file = " --set 'Rate law/Coefficients file=cli_shape_law.json'";
  fs::remove_all("cli_shape");
  Result r = run_pscreep("chain " + example("chain_oedometric.prm") + file +
                         " --set 'Rate law/Model=eq7 stress shape' --output cli_shape");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream("cli_shape/summary.json"));
  EXPECT_NE(j["rate_law"].get<std::string>().find("s_H = 1.5"), std::string::npos) << j["rate_law"];
  EXPECT_NE(j["flat_geometry"].get<std::string>().find("effective flat"), std::string::npos) << j["flat_geometry"];
  // eq7 (the default Model) must not read it as plain eq. 7: one error line, exit status 2
  fs::remove_all("cli_shape_refused");
  r = run_pscreep("chain " + example("chain_oedometric.prm") + file + " --output cli_shape_refused");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("holds a law of the form 'eq7 stress shape'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists("cli_shape_refused"));
}
