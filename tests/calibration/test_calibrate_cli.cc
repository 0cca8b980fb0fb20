// `pscreep calibrate` end to end on a tiny matrix with the real contact FEM (2 cases to
// Delta u = 0.005 R, and one held-out validation case set with --set): the law file and the
// report; resume from the cache; `pscreep report`; a chain run that uses the law; bad input;
// and the same sweep (without the validation case) under mpirun -np 2.
#include "../cli_helpers.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
  using Result = pscreep_test::CliResult;

  Result run(const std::string &prefix, const std::string &args)
  {
    return pscreep_test::run_pscreep(args, prefix, "cal");
  }

  const std::string tiny = std::string(PSCREEP_SOURCE_DIR) + "/examples/calibration_quartz.prm" +
                           " --set 'Calibration/Contact families=grain-grain' --set 'Calibration/Temperatures=873'" +
                           " --set 'Time stepping/Stop Delta u=0.005' --set 'Report/Convergence levels=0.002, 0.005'" +
                           " --set 'Calibration/Samples per case=15'" +
                           " --set 'Calibration/Design=full factorial' --set 'Calibration/Grain radii=40e-6'" +
                           " --set 'Calibration/Forces=0.5' --set 'Calibration/Initial flat fractions=0'" +
                           " --set 'Calibration/Film retardations=1, 1e-3' --set 'Report/Compared laws='";

  const std::string validated = tiny + " --set 'Validation/Film retardations=0.01'";

  nlohmann::json json_of(const std::string &file) { return nlohmann::json::parse(std::ifstream(file)); }
}  // namespace

TEST(CalibrateCli, ACaseMatrixThatCannotDetermineTheLawIsRefusedWithAdvice)
{
  // One fast-film case: the fit runs off along beta's flat valley. A clear input error (exit 2),
  // not an invalid law file or a crash.
  fs::remove_all("cal_one");
  const std::string one = tiny + " --set 'Calibration/Film retardations=1'";
  const Result r = run("", "calibrate " + one + " --output cal_one");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("do not determine it"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("add cases"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("cal_one/calibrated_law.json"));
}

TEST(CalibrateCli, TinyMatrixLawReportAndUse)
{
  fs::remove_all("cal_tiny");
  Result r = run("", "calibrate " + validated + " --output cal_tiny");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto law = json_of("cal_tiny/calibrated_law.json");
  EXPECT_EQ(law["provenance"]["objective"], "convergence time");
  EXPECT_EQ(law["provenance"]["validation_cases"], nlohmann::json::array({"gg_R4e-05_N0.5_a00_T873_fr0.01"}));
  EXPECT_GT(law["coefficients"]["alpha"].get<double>(), 0.);
  EXPECT_GT(law["standard_errors"]["beta"].get<double>(), 0.);
  EXPECT_EQ(law["validity"]["temperature"][0], 873.);
  EXPECT_EQ(law["provenance"]["cases"].size(), 2u);
  const auto summary = json_of("cal_tiny/summary.json");
  EXPECT_EQ(summary["cases_computed"], 3);
  EXPECT_EQ(summary["validation_cases"], 1);
  EXPECT_EQ(summary["residuals"]["quantity"], "ln time to convergence level");
  // the held-out case is reported apart, with the same per-law fields, on total convergence
  const auto report = json_of("cal_tiny/report/summary.json");
  for (const char *key : {"max_abs_time_error", "median_abs_time_error", "worst_time_case", "max_abs_rate_error"})
    EXPECT_TRUE(report["validation"]["eq7_calibrated"].contains(key)) << key;
  EXPECT_EQ(report["validation"]["eq7_calibrated"]["worst_time_case"], "gg_R4e-05_N0.5_a00_T873_fr0.01");
  EXPECT_EQ(report["validation_cases"].size(), 1u);
  EXPECT_EQ(report["cases"].size(), 2u);
  EXPECT_TRUE(fs::exists("cal_tiny/cases/gg_R4e-05_N0.5_a00_T873_fr0.01.h5"));
  // the calibrated law reaches the convergence levels closer to the FEM than the default law
  EXPECT_LT(summary["report"]["eq7_calibrated"]["median_abs_time_error"].get<double>(),
            summary["report"]["eq7_default"]["median_abs_time_error"].get<double>());
  EXPECT_TRUE(fs::exists("cal_tiny/report/report.md"));
  EXPECT_TRUE(fs::exists("cal_tiny/cases/gg_R4e-05_N0.5_a00_T873_fr1.h5"));

  // resume: everything from the cache
  r = run("", "calibrate " + validated + " --output cal_tiny");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of("cal_tiny/summary.json")["cases_cached"], 3);
  EXPECT_EQ(json_of("cal_tiny/calibrated_law.json")["coefficients"], law["coefficients"]);

  // report again, into another directory, with a compared law fitted on the same cases: in the
  // matrix and the validation blocks with the same fields as the two laws, its law file written
  fs::remove_all("cal_report");
  r = run("", "report cal_tiny --set 'Report/Compared laws=eq7 with effective flat' --output cal_report");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto again = json_of("cal_report/summary.json");
  EXPECT_EQ(again["cases"].size(), 2u);
  EXPECT_EQ(again["validation_cases"].size(), 1u);
  const std::string compared = "fit_eq7_with_effective_flat";
  ASSERT_EQ(again["laws"].size(), 3u);
  EXPECT_EQ(again["laws"][2]["key"], compared);
  for (const char *block : {"matrix", "validation"})
    for (const char *key : {"max_abs_time_error", "median_abs_time_error", "worst_time_case", "max_abs_rate_error"})
      {
        EXPECT_TRUE(again[block][compared].contains(key)) << block << " " << key;
        EXPECT_TRUE(again[block]["eq7_calibrated"].contains(key)) << block << " " << key;
      }
  // the two laws of the run are those of the first report
  EXPECT_EQ(again["matrix"]["eq7_calibrated"], report["matrix"]["eq7_calibrated"]);
  EXPECT_EQ(again["validation"]["eq7_default"], report["validation"]["eq7_default"]);
  const auto compared_law = json_of("cal_report/compared_laws/" + compared + ".json");
  EXPECT_FALSE(compared_law.contains("rate_law"));  // eq. 7
  EXPECT_EQ(compared_law["flat_geometry"]["model"], "effective flat");
  for (const char *c : {"alpha", "beta"})
    EXPECT_EQ(again["laws"][2]["coefficients"][c], compared_law["coefficients"][c]);
  // the effective flat removes the cap's early lag: the young tiny contacts are fitted closer
  EXPECT_LT(again["matrix"][compared]["max_abs_time_error"].get<double>(),
            again["matrix"]["eq7_calibrated"]["max_abs_time_error"].get<double>());

  // a calibration directory written before Report/Compared laws existed (its parameters.prm
  // without the entry): the two-law report it gave
  fs::remove_all("cal_old");
  fs::copy("cal_tiny", "cal_old", fs::copy_options::recursive);
  {
    std::ifstream in("cal_tiny/parameters.prm");
    std::ofstream out("cal_old/parameters.prm");
    for (std::string line; std::getline(in, line);)
      if (line.find("Compared laws") == std::string::npos) out << line << "\n";
  }
  r = run("", "report cal_old --output cal_old_report");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto old_report = json_of("cal_old_report/summary.json");
  EXPECT_EQ(old_report["laws"].size(), 2u);
  EXPECT_EQ(old_report["matrix"], report["matrix"]);
  EXPECT_EQ(old_report["validation"], report["validation"]);

  // a chain run with the law: recorded, and warned about the grain radius outside the range
  fs::remove_all("cal_chain");
  r = run("", "chain " + std::string(PSCREEP_SOURCE_DIR) +
                "/examples/chain_oedometric.prm --set 'Rate law/Coefficients file=cal_tiny/calibrated_law.json' "
                "--set 'Conditions/Temperature=823' --output cal_chain");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("outside the calibrated range"), std::string::npos) << r.err;
  const auto chain = json_of("cal_chain/summary.json");
  EXPECT_NE(chain["rate_law"].get<std::string>().find("cal_tiny/calibrated_law.json"), std::string::npos);
  EXPECT_EQ(chain["rate_law_validity"]["conditions_outside"].size(), 1u);
  r = run("", "chain " + std::string(PSCREEP_SOURCE_DIR) +
                "/examples/chain_oedometric.prm --set 'Rate law/Coefficients file=cal_tiny/calibrated_law.json' "
                "--set 'Conditions/Temperature=823' --set 'Rate law/Validity check=refuse' --output cal_chain2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("temperature"), std::string::npos) << r.err;

  // the same for a (tiny) aggregate creep: warned and recorded, or refused before any output
  const std::string creep =
    "aggregate " + std::string(PSCREEP_SOURCE_DIR) +
    "/examples/creep_3d_873K_80MPa_fast.prm --set 'Rate law/Coefficients file=cal_tiny/calibrated_law.json' "
    "--set 'Creep/Temperature=823' --set 'Pack/Number of spheres=40' "
    "--set 'Preparation/Number of cycles=1' --set 'Creep/Stop strain=0.001' "
    "--set 'Creep/Checkpoint interval=0' --set 'Output/Write VTP=false'";
  fs::remove_all("cal_creep");
  r = run("", creep + " --output cal_creep");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("outside the calibrated range"), std::string::npos) << r.err;
  const auto agg = json_of("cal_creep/summary.json")["rate_law_validity"];
  EXPECT_TRUE(agg["ranges_known"].get<bool>());
  EXPECT_GE(agg["conditions_outside"].size(), 1u);
  EXPECT_NE(agg["conditions_outside"].dump().find("temperature"), std::string::npos);
  EXPECT_GE(agg["contacts_outside_at_start"].get<int>(), 0);
  fs::remove_all("cal_creep2");
  r = run("", creep + " --set 'Rate law/Validity check=refuse' --output cal_creep2");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("temperature"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("cal_creep2"));
}

// The aggregate check: a pack prepared once, its creep with the default and the calibrated law.
// The default run must be the very run `pscreep aggregate` makes of the same pack; the tiny
// calibration's law (both coefficients below the defaults) converges every contact faster, so
// it reaches every strain sooner; the check's settings are not part of the FEM cache key.
TEST(CalibrateCli, AggregateCheck)
{
  fs::remove_all("cal_agg");
  const std::string check = " --set 'Aggregate check/Enable=true' --set 'Aggregate check/Number of spheres=30'"
                            " --set 'Aggregate check/Film retardations=1' --set 'Aggregate check/Stop porosity=0.36'"
                            " --set 'Aggregate check/Report strains=0.002, 0.005'";
  Result r = run("", "calibrate " + tiny + check + " --output cal_agg");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto law = json_of("cal_agg/calibrated_law.json")["coefficients"];
  ASSERT_LT(law["alpha"].get<double>(), 1.);
  ASSERT_LT(law["beta"].get<double>(), 0.125);
  const auto agg = json_of("cal_agg/report/summary.json")["aggregate_check"];
  ASSERT_EQ(agg["runs"].size(), 2u);
  const auto &def = agg["runs"][0], &cal = agg["runs"][1];
  EXPECT_EQ(def["law"], "eq7_default");
  EXPECT_EQ(cal["law"], "eq7_calibrated");
  for (const char *e : {"0.002", "0.005"})
    {
      ASSERT_TRUE(def["time_at_strain"][e].is_number()) << agg.dump();
      EXPECT_LT(cal["time_at_strain"][e].get<double>(), def["time_at_strain"][e].get<double>()) << e;
    }
  EXPECT_TRUE(cal["rate_law_validity"]["ranges_known"].get<bool>());
  EXPECT_EQ(json_of("cal_agg/summary.json")["aggregate_check"], agg);
  std::ifstream md("cal_agg/report/report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("What the calibration changes for the aggregate"), std::string::npos);

  // the same creep of the same pack by `pscreep aggregate` directly, default law
  fs::remove_all("cal_agg_direct");
  std::ofstream("cal_agg_creep.prm") << "subsection Aggregate\n  set Task = creep\nend\n";
  r = run("", "aggregate cal_agg_creep.prm --set 'Pack/Number of spheres=30'"
              " --set 'Pack/Prepared pack file=cal_agg/report/aggregate/pack/prepared_pack.h5'"
              " --set 'Creep/Stop porosity=0.36' --set 'Creep/Report strains=0.002, 0.005'"
              " --set 'Creep/Report porosities=0.36' --set 'Output/Write VTP=false' --output cal_agg_direct");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of("cal_agg_direct/summary.json")["time_at_strain"], def["time_at_strain"]);

  // another pack for the check is another run: refused over the first, which stays as it was
  const std::string before = pscreep_test::slurp("cal_agg/summary.json");
  r = run("", "calibrate " + tiny + check + " --set 'Aggregate check/Seed=2' --output cal_agg");
  ASSERT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("Aggregate check/Seed = 1 there, 2 here"), std::string::npos) << r.err;
  EXPECT_EQ(pscreep_test::slurp("cal_agg/summary.json"), before);
  // ... and replaced with --overwrite, the FEM cases still coming from the cache (kept)
  r = run("", "calibrate " + tiny + check + " --set 'Aggregate check/Seed=2' --output cal_agg --overwrite");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json_of("cal_agg/summary.json")["cases_cached"], 2);
}

TEST(CalibrateCli, BadInput)
{
  Result r = run("", "calibrate " + tiny + " --set 'Calibration/Forces=0' --output cal_bad");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Calibration/Forces"), std::string::npos) << r.err;
  r = run("", "calibrate " + tiny + " --set 'Evolution/Temperature=900' --output cal_bad");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Calibration/Temperatures"), std::string::npos) << r.err;
  r = run("", "report no_such_dir");
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists("cal_bad/calibrated_law.json"));
}

TEST(CalibrateCli, MpirunTwoRanks)
{
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  fs::remove_all("cal_mpi");
  const Result r = run("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 ",
                       "calibrate " + tiny + " --output cal_mpi");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("[rank 1]"), std::string::npos) << r.err;
  const auto law = json_of("cal_mpi/calibrated_law.json");
  // same cases, same fit, on 1 or 2 ranks (and the held-out case of cal_tiny changed nothing)
  if (fs::exists("cal_tiny/calibrated_law.json"))
    {
      EXPECT_EQ(law["coefficients"], json_of("cal_tiny/calibrated_law.json")["coefficients"]);
    }
}
