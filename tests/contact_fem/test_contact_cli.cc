// `pscreep contact` end to end: the examples run and write the output contract; bad input
// gives one clear error line and a non-zero exit status before anything is written.
#include "../../common/digby.h"
#include "../../common/hdf5_file.h"
#include "../../common/material.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  struct Result
  {
    int status;
    std::string err;
  };

  Result run_pscreep(const std::string &args)
  {
    const std::string cmd = std::string(PSCREEP_BINARY) + " " + args + " 2> contact_cli_stderr.txt > contact_cli_stdout.txt";
    const int rc = std::system(cmd.c_str());
    std::ostringstream s;
    s << std::ifstream("contact_cli_stderr.txt").rdbuf();
    return {WEXITSTATUS(rc), s.str()};
  }

  std::string example(const std::string &name)
  {
    return std::string(PSCREEP_SOURCE_DIR) + "/examples/" + name;
  }
}  // namespace

TEST(ContactCli, ElasticHertzExample)
{
  fs::remove_all("cli_contact_hertz");
  const Result r = run_pscreep("contact " + example("contact_elastic_hertz.prm") +
                           " --set \"Elastic/Loads=0.01, 1\" --output cli_contact_hertz");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream("cli_contact_hertz/summary.json"));
  EXPECT_EQ(j["mode"], "elastic");
  ASSERT_EQ(j["loads"].size(), 2u);
  pscreep::HDF5File h5("cli_contact_hertz/results.h5", pscreep::HDF5File::Mode::read_only);
  const auto N = h5.read("/elastic/force"), a = h5.read("/elastic/contact_radius"),
             dh = h5.read("/elastic/approach"), integral = h5.read("/elastic/pressure_integral");
  EXPECT_EQ(h5.read_attribute("/elastic/contact_radius", "units"), "m");
  EXPECT_EQ(h5.read_attribute("/elastic/max_stress", "units"), "Pa");
  EXPECT_EQ(h5.read_attribute("/elastic/profiles/load_1/sigma_n", "units"), "Pa");
  const pscreep::Material q;
  for (std::size_t k = 0; k < N.size(); ++k)
    {
      // Hertz for two identical grains: E* = E_Y/(1-nu^2), r_ij = R.
      const auto h = pscreep::digby::state_from_force(q.contact_modulus_grain_grain(), 40e-6, 0., N[k]);
      EXPECT_NEAR(a[k] / h.radius, 1., 0.01);
      EXPECT_NEAR(integral[k] / N[k], 1., 0.01);
      EXPECT_GT(dh[k], 0.);
    }
  EXPECT_TRUE(fs::exists("cli_contact_hertz/elastic_load_1.vtu"));
  EXPECT_TRUE(fs::exists("cli_contact_hertz/parameters.prm"));
}

TEST(ContactCli, BadInputIsOneClearLine)
{
  fs::remove_all("cli_contact_bad");
  for (const std::string set : {"Elastic/Loads=0", "Contact geometry/Initial flat radius=40e-6",
                                "Contact geometry/Grain radius=-1"})
    {
      const Result r = run_pscreep("contact " + example("contact_elastic_hertz.prm") + " --set \"" + set +
                               "\" --output cli_contact_bad");
      EXPECT_EQ(r.status, 2) << set << ": " << r.err;
      EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists("cli_contact_bad")) << set;
    }
}
