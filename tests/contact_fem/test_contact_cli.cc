// `pscreep contact` end to end: the examples run and write the output contract; bad input
// gives one clear error line and a non-zero exit status before anything is written; a run
// killed with SIGKILL resumes to the uninterrupted answer, bitwise.
#include "../../common/digby.h"
#include "../../common/hdf5_file.h"
#include "../../common/material.h"
#include "../cli_helpers.h"
#include "../same_outputs.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

using pscreep_test::example;
using Result = pscreep_test::CliResult;

namespace
{
  Result run_pscreep(const std::string &args) { return pscreep_test::run_pscreep(args, "", "contact_cli"); }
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
  const auto N = h5.read("/elastic/force"), a = h5.read("/elastic/contact_radius"), dh = h5.read("/elastic/approach"),
             integral = h5.read("/elastic/pressure_integral");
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
  for (const std::string set :
       {"Elastic/Loads=0", "Contact geometry/Initial flat radius=40e-6", "Contact geometry/Grain radius=-1"})
    {
      const Result r = run_pscreep("contact " + example("contact_elastic_hertz.prm") + " --set \"" + set +
                                   "\" --output cli_contact_bad");
      EXPECT_EQ(r.status, 2) << set << ": " << r.err;
      EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists("cli_contact_bad")) << set;
    }
}

TEST(ContactCli, EvolutionExampleAndResume)
{
  fs::remove_all("cli_contact_evo");
  const std::string short_run = " --set \"Time stepping/Stop Delta u=0.004\" --set \"Output/Profile Delta u=0, 0.004\"";
  Result r = run_pscreep("contact " + example("contact_evolution_873K_slow.prm") + short_run +
                         " --set \"Time stepping/Maximum number of steps=20\" --output cli_contact_evo");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream("cli_contact_evo/summary.json"))["stop_reason"],
            "maximum number of steps");
  r = run_pscreep("contact --resume cli_contact_evo --set \"Time stepping/Maximum number of steps=100000\"");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream("cli_contact_evo/summary.json"));
  EXPECT_EQ(j["stop_reason"], "stop Delta u");
  EXPECT_GE(j["final_delta_u"].get<double>(), 0.004 * 40e-6);
  pscreep::HDF5File h5("cli_contact_evo/results.h5", pscreep::HDF5File::Mode::read_only);
  for (const char *name : {"time", "delta_u", "elastic_approach", "contact_radius", "flat_radius", "mean_stress",
                           "delta_u_rate", "fem_rate", "eq7_rate", "rate_ratio"})
    EXPECT_TRUE(h5.exists(std::string("/time_series/") + name)) << name;
  EXPECT_EQ(h5.read_attribute("/time_series/eq7_rate", "units"), "m/s");
  const auto ratio = h5.read("/time_series/rate_ratio"), fem = h5.read("/time_series/fem_rate"),
             eq7 = h5.read("/time_series/eq7_rate");
  for (std::size_t i = 0; i < ratio.size(); ++i) EXPECT_NEAR(ratio[i], fem[i] / eq7[i], 1e-12 * ratio[i]);
  EXPECT_TRUE(h5.exists("/profiles/1/sigma_n") && h5.exists("/profiles/1/c") && h5.exists("/profiles/1/J"));
  EXPECT_TRUE(fs::exists("cli_contact_evo/evolution_profile_1.vtu"));
}

// An evolution killed with SIGKILL after its first checkpoint and continued with --resume
// gives every time series of an uninterrupted run, bitwise (the checkpoint holds the state and
// the step controller's history; it is written to a temporary file and renamed, so a kill
// never leaves a partial one).
TEST(ContactCli, KilledEvolutionResumesToTheSameAnswer)
{
  const std::string run = "contact " + example("contact_evolution_873K_slow.prm") +
                          " --set \"Time stepping/Stop Delta u=0.004\" --set \"Time stepping/Checkpoint interval=5\""
                          " --set \"Output/Write VTU=false\" --output ";
  fs::remove_all("cli_contact_full");
  fs::remove_all("cli_contact_killed");
  ASSERT_EQ(run_pscreep(run + "cli_contact_full").status, 0);
  const std::string kill_after_first_checkpoint =
    "(" + std::string(PSCREEP_BINARY) + " " + run +
    "cli_contact_killed > contact_killed.log 2>&1 & pid=$!; "
    "while [ ! -f cli_contact_killed/checkpoint.h5 ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; "
    "kill -9 $pid; wait $pid)";
  EXPECT_NE(std::system(kill_after_first_checkpoint.c_str()), 0);
  ASSERT_TRUE(fs::exists("cli_contact_killed/checkpoint.h5"));
  ASSERT_FALSE(fs::exists("cli_contact_killed/summary.json")) << "the run ended before it was killed";
  const Result r = run_pscreep("contact --resume cli_contact_killed");
  ASSERT_EQ(r.status, 0) << r.err;
  const pscreep::HDF5File a("cli_contact_full/results.h5", pscreep::HDF5File::Mode::read_only);
  const pscreep::HDF5File b("cli_contact_killed/results.h5", pscreep::HDF5File::Mode::read_only);
  for (const char *name :
       {"time", "time_step", "delta_u", "convergence", "contact_radius", "fem_rate", "fixed_point_iterations"})
    EXPECT_EQ(a.read(std::string("/time_series/") + name), b.read(std::string("/time_series/") + name)) << name;
  const auto s1 = nlohmann::json::parse(std::ifstream("cli_contact_full/summary.json"));
  const auto s2 = nlohmann::json::parse(std::ifstream("cli_contact_killed/summary.json"));
  EXPECT_EQ(s1["steps"], s2["steps"]);
  EXPECT_EQ(s1["rejected_steps"], s2["rejected_steps"]);
  pscreep_test::expect_same_outputs("cli_contact_full", "cli_contact_killed", {"wall_seconds", "finished_utc"});

  // A resume continues with the run's own parameters: others are refused, the directory unchanged.
  const auto before = pscreep_test::snapshot("cli_contact_killed");
  Result refused = run_pscreep("contact --resume cli_contact_killed --set \"Evolution/Temperature=823\"");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("'Evolution/Temperature' cannot change"), std::string::npos) << refused.err;
  refused = run_pscreep("contact " + example("contact_evolution_873K_slow.prm") + " --resume cli_contact_killed");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("give no input file"), std::string::npos) << refused.err;
  const Result noop = run_pscreep("contact --resume cli_contact_killed");
  EXPECT_EQ(noop.status, 0);
  EXPECT_NE(noop.err.find("nothing to resume"), std::string::npos) << noop.err;
  EXPECT_EQ(pscreep_test::snapshot("cli_contact_killed"), before);

  // The checkpoint of a run at 823 K in place of this one's (as if killed): refused.
  ASSERT_EQ(run_pscreep(run + "cli_contact_823 --set \"Evolution/Temperature=823\"").status, 0);
  fs::copy_file("cli_contact_823/checkpoint.h5", "cli_contact_killed/checkpoint.h5",
                fs::copy_options::overwrite_existing);
  fs::remove("cli_contact_killed/summary.json");
  refused = run_pscreep("contact --resume cli_contact_killed");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("other parameters"), std::string::npos) << refused.err;
}
