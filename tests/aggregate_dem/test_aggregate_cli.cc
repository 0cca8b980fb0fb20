// `pscreep aggregate` end to end on a small pack: prepare + dry compaction writes the
// documented outputs; the saved pack is loaded by a second run and gives the same table;
// bad input fails with one line, exit status 2 and nothing overwritten.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  int pscreep(const std::string &args, const std::string &log = "cli.log")
  {
    const std::string cmd = std::string(PSCREEP_BINARY) + " aggregate " + args + " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string text(const std::string &path)
  {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  const std::string small = " --set 'Pack/Number of spheres=40' --set 'Preparation/Number of cycles=1'";
}  // namespace

TEST(AggregateCli, PrepareCompactAndReload)
{
  fs::remove_all("cli_prepare");
  ASSERT_EQ(pscreep(std::string(PSCREEP_SOURCE_DIR) + "/examples/pack_240.prm --output cli_prepare" + small), 0)
    << text("cli.log");
  for (const char *f : {"parameters.prm", "summary.json", "results.h5", "prepared_pack.h5",
                        "spheres_prepared.vtp", "contacts_compacted.vtp"})
    EXPECT_TRUE(fs::exists(fs::path("cli_prepare") / f)) << f;
  const auto s = nlohmann::json::parse(text("cli_prepare/summary.json"));
  ASSERT_EQ(s["dry_compaction"].size(), 4u);
  EXPECT_EQ(s["dry_compaction"][0]["contacts"], 0);  // stress-free
  EXPECT_GT(s["dry_compaction"][3]["contacts"], 60);
  EXPECT_LT(s["dry_compaction"][3]["porosity"], s["dry_compaction"][1]["porosity"]);
  EXPECT_NEAR(s["dry_compaction"][2]["pressure"].get<double>(), 80e6, 1.);

  // A second run from the saved pack reproduces the table bitwise.
  fs::remove_all("cli_reload");
  ASSERT_EQ(pscreep("--output cli_reload --set 'Pack/Prepared pack file=cli_prepare/prepared_pack.h5'"), 0)
    << text("cli.log");
  const auto r = nlohmann::json::parse(text("cli_reload/summary.json"));
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(r["dry_compaction"][k]["porosity"], s["dry_compaction"][k]["porosity"]);
}

TEST(AggregateCli, BadInputNothingOverwritten)
{
  fs::create_directories("cli_bad");
  std::ofstream("cli_bad/summary.json") << "keep me";
  for (const std::string set : {"Pack/Number of spheres=0", "Pack/Radius standard deviation=40e-6",
                                "Pack/Initial porosity=0.3", "Compaction/Pressures=0, -40e6",
                                "Preparation/Maximum pressure=-1", "Pack/Prepared pack file=cli_bad/summary.json"})
    {
      EXPECT_EQ(pscreep("--output cli_bad --set '" + set + "'", "bad.log"), 2) << set;
      const std::string log = text("bad.log");
      EXPECT_NE(log.find("error"), std::string::npos) << log;
      EXPECT_EQ(text("cli_bad/summary.json"), "keep me") << set;
    }
}
