// `pscreep analyze` end to end: on a synthetic study it writes the documented files with the
// Table 2 of the truth; on real `pscreep chain` runs (2 temperatures x 2 pressures) it gives
// finite n and H and xi_late with a = 1 - xi; bad input fails with one line and exit status 2.
#include "synthetic_creep_runs.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  /// Exit status of `pscreep <args>`, its stdout and stderr in `log`.
  int run_pscreep(const std::string &args, const std::string &log = "analyze_cli.log")
  {
    const int status = std::system((std::string(PSCREEP_BINARY) + " " + args + " > " + log + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string text(const std::string &path)
  {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::string first_line(const std::string &path)
  {
    const std::string all = text(path);
    return all.substr(0, all.find('\n'));
  }
}  // namespace

TEST(AnalyzeCli, SyntheticStudyGivesTheTruthInAllFiles)
{
  const synthetic::Truth truth;
  fs::remove_all("cli_study");
  int i = 0;
  for (double T : {823., 873., 923.})
    for (double p : {40e6, 80e6})
      {
        synthetic::Run r;
        r.T = T, r.p = p;
        synthetic::sample(
          r, [](double s) { return 0.01 * std::pow(s, 0.35); }, truth.rate_constant(p, T, r.r), 1e-2, 0.15);
        for (double e : r.strain)
          {
            r.porosity.push_back(0.4 - 3 * e);
            r.extra["N_mean"].push_back(0.5 * (1 - 3 * e));
            r.extra["N_std"].push_back(0.3);
            r.extra["coordination_without_rattlers"].push_back(6 + 20 * e);
            r.extra["grain_grain/a_mean"].push_back(1e-5 * (1 + 5 * e));
          }
        synthetic::write_run(fs::path("cli_study") / "runs" / ("run_" + std::to_string(i++)), r);
      }
  ASSERT_EQ(run_pscreep("analyze cli_study"), 0) << text("analyze_cli.log");
  const fs::path out = "cli_study/analyze";
  for (const char *f :
       {"analysis.json", "table2.md", "runs.csv", "apparent_parameters.csv", "classic_law.csv", "summary.json",
        "parameters.prm", "curves/runs_run_0.csv", "analysis.html", "strain_time.png", "rate.png",
        "rate_conditions.png", "n_H_m.png", "microstructure.png", "geometry.png", "grain_size.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The page sets the paper's Table 2 beside ours, and a panel without data says why.
  const std::string page = text((out / "analysis.html").string());
  EXPECT_NE(page.find("Against the paper"), std::string::npos);
  EXPECT_NE(page.find("table2_paper"), std::string::npos);
  const auto j = nlohmann::json::parse(text((out / "analysis.json").string()));
  ASSERT_EQ(j["runs"].size(), 6u);
  ASSERT_EQ(j["table2"].size(), 1u);
  const auto &t = j["table2"][0];
  EXPECT_EQ(t["geometry"], "3d");
  EXPECT_NEAR(t["xi_late"].get<double>(), 0.35, 1e-6);
  EXPECT_NEAR(t["H0_kJ_per_mol"].get<double>(), 150., 0.15);
  EXPECT_NEAR(t["H_inf_kJ_per_mol"].get<double>(), 150., 0.15);
  EXPECT_NEAR(t["n0"].get<double>(), 1.7, 1.7e-3);
  EXPECT_NEAR(t["n_inf"].get<double>(), 1.7, 1.7e-3);
  EXPECT_TRUE(t["n0_uncertainty"].is_null());  // two pressures: the standard error is undefined
  EXPECT_FALSE(t["H0_uncertainty_kJ_per_mol"].is_null());
  // Units in the CSV headers; the Markdown table on stdout and in table2.md.
  EXPECT_NE(first_line((out / "runs.csv").string()).find("temperature [K]"), std::string::npos);
  EXPECT_NE(first_line((out / "curves/runs_run_0.csv").string()).find("strain_rate [1/s]"), std::string::npos);
  EXPECT_NE(text((out / "table2.md").string()).find("| 3d | 1 | 0.35"), std::string::npos)
    << text((out / "table2.md").string());
  EXPECT_NE(text("analyze_cli.log").find("| geometry |"), std::string::npos);
}

TEST(AnalyzeCli, FiguresOfADirectoryWithShellCharactersInItsName)
{
  // The plotting script is started with an argument vector, not through a shell: an output
  // directory named with quotes, $(...) and spaces gets its figures, and nothing else runs.
  ASSERT_TRUE(fs::exists("cli_study/runs"));  // from the test above
  const std::string name = "cli out $(touch pwned) \"x\" 'q'";
  fs::remove_all(name);
  fs::remove("pwned");
  // The test's own command line goes through a shell: the name in single quotes, each ' as '\''.
  ASSERT_EQ(run_pscreep("analyze cli_study --output 'cli out $(touch pwned) \"x\" '\\''q'\\'''"), 0)
    << text("analyze_cli.log");
  EXPECT_TRUE(fs::exists(fs::path(name) / "strain_time.png"));
  EXPECT_TRUE(fs::exists(fs::path(name) / "analysis.html"));
  EXPECT_FALSE(fs::exists("pwned"));
}

TEST(AnalyzeCli, RealChainRunsGiveConsistentExponents)
{
  fs::remove_all("cli_chains");
  const std::string example = std::string(PSCREEP_SOURCE_DIR) + "/examples/chain_oedometric.prm";
  for (double T : {823., 873.})
    for (double p : {40e6, 80e6})
      {
        std::ostringstream args;
        args << "chain " << example << " --set 'Conditions/Temperature=" << T << "' --set 'Conditions/Pressure=" << p
             << "' --output cli_chains/T" << T << "_p" << p / 1e6;
        ASSERT_EQ(run_pscreep(args.str(), "chain.log"), 0) << text("chain.log");
      }
  ASSERT_EQ(run_pscreep("analyze cli_chains --set Analysis/Figures=false"), 0) << text("analyze_cli.log");
  const auto j = nlohmann::json::parse(text("cli_chains/analyze/analysis.json"));
  ASSERT_EQ(j["runs"].size(), 4u);
  ASSERT_EQ(j["table2"].size(), 1u);
  const auto &table2 = j["table2"][0];
  EXPECT_EQ(table2["geometry"], "1d_oedometric");
  std::cout << "MEASURED chains: " << table2.dump() << "\n";
  for (const char *k : {"xi_late", "H0_kJ_per_mol", "H_inf_kJ_per_mol", "n0", "n_inf"})
    ASSERT_TRUE(table2[k].is_number()) << k << ": " << table2.dump();
  EXPECT_GT(table2["xi_late"].get<double>(), 0.);
  EXPECT_LT(table2["xi_late"].get<double>(), 1.);
  EXPECT_GT(table2["H0_kJ_per_mol"].get<double>(), 0.);
  EXPECT_GT(table2["n0"].get<double>(), 0.);
  // Against an independent estimate from the raw states of the late decade [t_end/10, t_end]:
  // xi by least squares of ln eps on ln t, a from central differences of the steps. (The
  // chain is not a power law there: the local exponent falls from ~0.70 to ~0.57 across the
  // decade, so a - (1 - xi) ~ -d ln(xi_local)/d ln t ~ 0.09 is a real departure, which the
  // paper's consistency check exists to show.)
  for (const auto &r : j["runs"])
    {
      const pscreep::HDF5File h5("cli_chains/" + r["name"].get<std::string>() + "/results.h5",
                                 pscreep::HDF5File::Mode::read_only);
      const auto t = h5.read("/time_series/time"), e = h5.read("/time_series/strain");
      std::vector<double> lt, le, lr;
      for (std::size_t i = 1; i + 1 < t.size(); ++i)
        if (t[i] >= t.back() / 10)
          {
            lt.push_back(std::log(t[i]));
            le.push_back(std::log(e[i]));
            lr.push_back(std::log((e[i + 1] - e[i - 1]) / (t[i + 1] - t[i - 1])));
          }
      const auto slope = [&](const std::vector<double> &y) {
        double mx = 0, my = 0, sxy = 0, sxx = 0;
        for (std::size_t i = 0; i < lt.size(); ++i) mx += lt[i] / lt.size(), my += y[i] / lt.size();
        for (std::size_t i = 0; i < lt.size(); ++i)
          sxy += (lt[i] - mx) * (y[i] - my), sxx += (lt[i] - mx) * (lt[i] - mx);
        return sxy / sxx;
      };
      const auto &late = r["exponents"]["late"];
      ASSERT_TRUE(late["a"]["available"].get<bool>()) << r.dump();
      ASSERT_GE(lt.size(), 15u);
      std::cout << "MEASURED " << r["name"] << ": xi_late " << late["xi"]["value"] << " (raw states " << slope(le)
                << "), a_late " << late["a"]["value"] << " (finite differences " << -slope(lr) << "), a - (1 - xi) "
                << late["checks"]["a_minus_1_minus_xi"] << "\n";
      EXPECT_NEAR(late["xi"]["value"].get<double>(), slope(le), 3e-3) << r["name"];
      EXPECT_NEAR(late["a"]["value"].get<double>(), -slope(lr), 5e-3) << r["name"];
      EXPECT_GT(late["xi"]["uncertainty"].get<double>(), 0.01);  // the curvature is reported
    }
  // The chains record no porosity: eq. 9 not available, the 1/rate test made.
  EXPECT_FALSE(j["runs"][0]["classic_law"]["log_rate_vs_porosity"]["available"].get<bool>());
  EXPECT_TRUE(j["runs"][0]["classic_law"]["inverse_rate_vs_time"]["available"].get<bool>());
}

TEST(AnalyzeCli, BadInputFailsWithOneLine)
{
  fs::remove_all("cli_no_runs");
  fs::create_directories("cli_no_runs/empty");
  EXPECT_EQ(run_pscreep("analyze cli_no_runs"), 2);
  const std::string log = text("analyze_cli.log");
  EXPECT_NE(log.find("pscreep analyze: error: no creep runs to analyse"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_EQ(run_pscreep("analyze does_not_exist"), 2);
  EXPECT_EQ(run_pscreep("analyze cli_no_runs --set 'Analysis/Strain levels=0.01, 2'"), 2);
  EXPECT_NE(text("analyze_cli.log").find("Analysis/Strain levels"), std::string::npos);
}

TEST(AnalyzeCli, RealAggregateStudyIsInvariantToAGlobalRateFactor)
{
  // Two small 3-D studies (30 spheres, to phi = 0.3) from one prepared pack: T = 823, 873 K at
  // 80 MPa and 40 MPa at 873 K, with the rate law's multiplier F = 1 and F = 4. The creep under
  // F = 4 passes through the same states at t/4, so every dimensionless result must agree and
  // every rate at a strain level must be 4 times larger.
  const std::string example = std::string(PSCREEP_SOURCE_DIR) + "/examples/pack_240.prm";
  fs::remove_all("cli_agg");
  ASSERT_EQ(run_pscreep("aggregate " + example +
                          " --output cli_agg/F1/pack --set 'Pack/Number of spheres=30'"
                          " --set 'Preparation/Number of cycles=1' --set 'Compaction/Pressures=0'",
                        "agg.log"),
            0)
    << text("agg.log");
  const struct
  {
    const char *name, *T, *p;
  } runs[] = {{"T823_p80", "823", "80e6"}, {"T873_p40", "873", "40e6"}, {"T873_p80", "873", "80e6"}};
  for (const char *F : {"1", "4"})
    for (const auto &c : runs)
      ASSERT_EQ(
        run_pscreep("aggregate " + example + " --output cli_agg/F" + F + "/" + c.name +
                      " --set 'Aggregate/Task=creep' --set 'Pack/Prepared pack file=cli_agg/F1/pack/prepared_pack.h5'"
                      " --set 'Creep/Stop porosity=0.3' --set 'Output/Write VTP=false'" +
                      " --set 'Rate law/Rate multiplier F=" + F + "' --set 'Creep/Temperature=" + c.T +
                      "' --set 'Creep/Confining pressure=" + c.p + "'",
                    "agg.log"),
        0)
        << text("agg.log");
  for (const char *F : {"1", "4"})
    ASSERT_EQ(run_pscreep(std::string("analyze cli_agg/F") + F + " --set Analysis/Figures=false"), 0)
      << text("analyze_cli.log");
  const auto a = nlohmann::json::parse(text("cli_agg/F1/analyze/analysis.json"));
  const auto b = nlohmann::json::parse(text("cli_agg/F4/analyze/analysis.json"));
  // The prepare run is skipped with its reason; the three creep runs are read with their conditions.
  ASSERT_EQ(a["skipped_runs"].size(), 1u);
  EXPECT_NE(a["skipped_runs"][0]["reason"].get<std::string>().find("not a creep run"), std::string::npos);
  ASSERT_EQ(a["runs"].size(), 3u);
  ASSERT_EQ(b["runs"].size(), 3u);
  EXPECT_EQ(a["runs"][0]["conditions"]["geometry"], "3d");
  EXPECT_EQ(a["runs"][0]["conditions"]["temperature_K"], 823.);
  EXPECT_EQ(a["runs"][1]["conditions"]["pressure_Pa"], 40e6);
  const double r = a["runs"][0]["conditions"]["mean_radius_m"].get<double>();
  EXPECT_GT(r, 0.9 * 40e-6);  // mean 40 um, standard deviation 2.7 um, 30 spheres
  EXPECT_LT(r, 1.1 * 40e-6);
  EXPECT_TRUE(a["runs"][0]["classic_law"]["log_rate_vs_porosity"]["available"].get<bool>());
  // Table 2 agrees; rates at every strain level scale by F.
  const auto &ta = a["table2"][0], &tb = b["table2"][0];
  std::cout << "MEASURED 3-D F=1: " << ta.dump() << "\nMEASURED 3-D F=4: " << tb.dump() << "\n";
  for (const char *k : {"xi_late", "H0_kJ_per_mol", "H_inf_kJ_per_mol", "n0", "n_inf"})
    {
      ASSERT_TRUE(ta[k].is_number()) << k << ": " << ta.dump();
      EXPECT_NEAR(tb[k].get<double>() / ta[k].get<double>(), 1., 1e-4) << k;
    }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < a["runs"][i]["at_strain_levels"].size(); ++k)
      {
        const auto &x = a["runs"][i]["at_strain_levels"][k], &y = b["runs"][i]["at_strain_levels"][k];
        if (x["rate_per_s"].is_null()) continue;
        EXPECT_NEAR(y["rate_per_s"].get<double>() / x["rate_per_s"].get<double>(), 4., 4e-9);
        EXPECT_NEAR(y["time_s"].get<double>() / x["time_s"].get<double>(), 0.25, 1e-12);
      }
}
