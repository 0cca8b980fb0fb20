// Regression outputs of every example: each tests/reference/<example>.json holds a command
// line (the example, shortened by --set for the default set; <example>.full.json: the example
// as it is, label heavy) and the key numbers of its summary.json, each with a relative
// tolerance. A physics result that drifts fails here instead of going unnoticed.
// Regenerate deliberately (after a change that is meant to move the numbers) with
//   scripts/update_references.sh [build directory] [reference names...]
// and commit the new tests/reference/*.json with the change that explains it.
#include "../cli_helpers.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>

namespace fs = std::filesystem;

namespace
{
  const fs::path reference_dir = fs::path(PSCREEP_SOURCE_DIR) / "tests" / "reference";

  // "default" (the shortened variants, <name>.json) or "full" (<name>.full.json).
  std::string variant()
  {
    const char *v = std::getenv("PSCREEP_REFERENCE_VARIANT");
    return v ? v : "default";
  }

  std::vector<std::string> reference_files()
  {
    std::vector<std::string> files;
    const bool full = variant() == "full";
    for (const auto &e : fs::directory_iterator(reference_dir))
      {
        const std::string name = e.path().filename().string();
        const bool is_full = name.size() > 10 && name.substr(name.size() - 10) == ".full.json";
        if (e.path().extension() == ".json" && is_full == full) files.push_back(name);
      }
    std::sort(files.begin(), files.end());
    return files;
  }

  std::string test_name(const ::testing::TestParamInfo<std::string> &info)
  {
    return std::regex_replace(info.param.substr(0, info.param.find(".json")), std::regex("[^A-Za-z0-9]"), "_");
  }
}  // namespace

class Reference : public ::testing::TestWithParam<std::string>
{
};

TEST_P(Reference, SummaryMatches)
{
  const std::string file = (reference_dir / GetParam()).string();
  const auto ref = nlohmann::json::parse(pscreep_test::slurp(file));
  const std::string output = "reference_" + test_name({GetParam(), 0});
  fs::remove_all(output);
  const std::string args = std::regex_replace(ref.at("arguments").get<std::string>(), std::regex("(^| )examples/"),
                                              "$1" + std::string(PSCREEP_SOURCE_DIR) + "/examples/");
  const auto r =
    pscreep_test::run_pscreep(ref.at("command").get<std::string>() + " " + args + " --output " + output, "", output);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(pscreep_test::slurp(output + "/summary.json"));
  const std::string regenerate = "; if this change of the result is deliberate, regenerate with "
                                 "'scripts/update_references.sh build " +
                                 GetParam().substr(0, GetParam().find(".json")) + "' and commit " +
                                 file.substr(file.find("tests/reference")) + " with it";
  ASSERT_FALSE(ref.at("quantities").empty());
  for (const auto &[key, q] : ref.at("quantities").items())
    {
      const nlohmann::json::json_pointer pointer(key);
      ASSERT_TRUE(summary.contains(pointer)) << key << " is missing from summary.json" << regenerate;
      ASSERT_TRUE(summary[pointer].is_number()) << key << " = " << summary[pointer] << regenerate;
      ASSERT_TRUE(q.at("value").is_number()) << key << " has no reference value yet" << regenerate;
      const double actual = summary[pointer].get<double>(), expected = q.at("value").get<double>();
      const double rtol = q.at("rtol").get<double>();
      EXPECT_LE(std::abs(actual - expected), rtol * std::abs(expected))
        << key << " = " << actual << ", reference " << expected << " (relative tolerance " << rtol << ": "
        << q.value("why", std::string()) << ")" << regenerate;
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, Reference, ::testing::ValuesIn(reference_files()), test_name);
