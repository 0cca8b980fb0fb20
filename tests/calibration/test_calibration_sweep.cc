// The sweep machinery with a model that stands in for the FEM: eq. 7 with known coefficients
// integrated along the Digby/cap geometry. Checks the cache (no re-run), the resume after a
// failed case, the FEM key, the fit samples, and that the fit recovers the coefficients.
#include "../../calibration/calibrated_law.h"
#include "../../laws/eq7_rate_law.h"
#include "../../calibration/calibration_parameters.h"
#include "../../calibration/sweep.h"
#include "../../common/input_error.h"
#include "../../common/work_distribution.h"
#include "eq7_stand_in.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <sstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;
namespace fs = std::filesystem;

namespace
{
  const Material quartz;
  const Eq7RateLaw truth(1.4, 0.09);
  int runs = 0;

  ContactRunSeries eq7_model(const CalibrationCase &c)
  {
    ++runs;
    return pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-8);
  }

  std::vector<CalibrationCase> matrix()
  {
    return case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {1e-6}, {773., 873.},
                       {1., 1e-3});
  }
}  // namespace

TEST(CalibrationSweep, CachesResumesAndFits)
{
  fs::remove_all("sweep_cache");
  std::ostringstream log;
  const auto cases = matrix();
  ASSERT_EQ(cases.size(), 8u);
  EXPECT_EQ(cases[0].id(), "gg_R4e-05_N0.5_a01e-06_T773_fr1");

  // First pass: one case fails; the others are cached and the error names the failing case.
  runs = 0;
  auto failing = [&](const CalibrationCase &c) {
    if (c.conditions.temperature == 873. && c.conditions.film_retardation == 1e-3 &&
        c.conditions.family == ContactFamily::grain_wall)
      throw ConvergenceError("Newton failed");
    return eq7_model(c);
  };
  try
    {
      run_sweep(cases, failing, "sweep_cache", "key1", MPI_COMM_WORLD, log);
      FAIL() << "a failed case must be an error";
    }
  catch (const ConvergenceError &e)
    {
      EXPECT_NE(std::string(e.what()).find("gw_R4e-05_N0.5_a01e-06_T873_fr0.001"), std::string::npos) << e.what();
    }
  EXPECT_EQ(runs, 7);

  // Resume: only the failed case runs.
  runs = 0;
  SweepResult r = run_sweep(cases, eq7_model, "sweep_cache", "key1", MPI_COMM_WORLD, log);
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(r.computed, 1u);
  EXPECT_EQ(r.reused, 7u);
  // Everything cached: nothing runs; another FEM key runs everything again.
  runs = 0;
  run_sweep(cases, eq7_model, "sweep_cache", "key1", MPI_COMM_WORLD, log);
  EXPECT_EQ(runs, 0);
  r = run_sweep(cases, eq7_model, "sweep_cache", "key2", MPI_COMM_WORLD, log);
  EXPECT_EQ(runs, 8);

  // Fit samples: uniform in ln a, and the fit recovers the coefficients of the stand-in model
  // (to the accuracy of the ln-ln interpolation of the series, 1e-4).
  std::vector<RateSample> samples;
  for (std::size_t i = 0; i < cases.size(); ++i)
    {
      const auto s = fit_samples(cases[i], r.series[i], quartz, 30);
      ASSERT_EQ(s.size(), 30u);
      EXPECT_NEAR(std::log(s[2].radius / s[1].radius), std::log(s[29].radius / s[28].radius), 1e-12);
      EXPECT_DOUBLE_EQ(s.front().radius, r.series[i].contact_radius.front());
      samples.insert(samples.end(), s.begin(), s.end());
    }
  const Eq7FitResult fit = fit_eq7(samples, Eq7FitParameters());
  EXPECT_NEAR(fit.alpha / 1.4, 1., 1e-4);
  EXPECT_NEAR(fit.beta / 0.09, 1., 1e-4);

  const ValidityRanges v = covered_ranges(cases, r.series);
  EXPECT_EQ(v.temperature[0], 773.);
  EXPECT_EQ(v.temperature[1], 873.);
  EXPECT_EQ(v.film_retardation[0], 1e-3);
  EXPECT_LT(v.contact_radius[0], v.contact_radius[1]);
  const nlohmann::json law = calibrated_law_json(fit, v, {{"test", true}});
  EXPECT_EQ(law["coefficients"]["alpha"], fit.alpha);
  EXPECT_EQ(law["validity"]["temperature"][1], 873.);

  fs::remove(case_file("sweep_cache", cases[3]));
  EXPECT_THROW(read_cached_cases(cases, "sweep_cache"), InputError);
}

// A cached case read back must be a usable series: NaN values and a time that runs backwards
// are refused (a report would otherwise fit them).
TEST(CalibrationSweep, SeriesWithNaNOrReversedTimeAreRefused)
{
  ContactRunSeries s;
  s.time = {0., 1., 2.};
  s.delta_u = {0., 1e-9, 2e-9};
  s.contact_radius = {1e-6, 1.1e-6, 1.2e-6};
  s.flat_radius = {0., 1e-7, 2e-7};
  s.elastic_approach = {1e-8, 1e-8, 1e-8};
  s.dissolution_rate = {1e-9, 1e-9, 1e-9};
  s.mean_dissolution_rate = s.dissolution_rate;
  s.force = 0.5;
  EXPECT_NO_THROW(s.validate("case"));
  ContactRunSeries bad = s;
  bad.delta_u[1] = std::nan("");
  EXPECT_THROW(bad.validate("case"), InputError);
  bad = s;
  bad.time = {0., 2., 1.};
  EXPECT_THROW(bad.validate("case"), InputError);
}

TEST(CalibrationSweep, RateOfChange)
{
  // exact for a linear function on a non-uniform grid; second order for a quadratic on a uniform one
  const std::vector<double> t{0., 1., 3., 7., 15.}, y{2., 5., 11., 23., 47.};
  for (double r : rate_of_change(t, y)) EXPECT_DOUBLE_EQ(r, 3.);
  const std::vector<double> tu{0., 1., 2., 3.}, yq{0., 1., 4., 9.};
  EXPECT_DOUBLE_EQ(rate_of_change(tu, yq)[1], 2.);
  EXPECT_DOUBLE_EQ(rate_of_change(tu, yq)[2], 4.);
}

TEST(CalibrationSweep, LongestFirstHandOut)
{
  // Grain-grain and grain-wall, fast and slow film, on 2 ranks: costs 1, 2, 2.5, 5; longest
  // first gives rank 0 the case {3} (load 5) and rank 1 {2, 1, 0} (load 5.5); round-robin
  // would give 3.5 and 7.
  const auto cases =
    case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3});
  std::vector<double> costs;
  for (const auto &c : cases) costs.push_back(expected_case_cost(c));
  EXPECT_EQ(costs, (std::vector<double>{1., 2., 2.5, 5.}));
  const auto plan = longest_first_assignment(costs, 2);
  EXPECT_EQ(plan[0], (std::vector<unsigned int>{3}));
  EXPECT_EQ(plan[1], (std::vector<unsigned int>{2, 1, 0}));
}

TEST(CalibrationSweep, CostGrowsWithTheStepsToTheStopLevel)
{
  // The steps at the increment limit go as R^2 / a^2 with the Hertz radius a ~ (N R)^(1/3).
  const auto one = [](double R, double N) {
    return expected_case_cost(case_matrix({ContactFamily::grain_grain}, {R}, {N}, {0.}, {873.}, {1.}).front());
  };
  EXPECT_NEAR(one(80e-6, 0.5), std::pow(2., 4. / 3.), 1e-12);
  EXPECT_NEAR(one(40e-6, 0.0625), 4., 1e-12);
  EXPECT_NEAR(one(20e-6, 2.), std::pow(2., -4. / 3.) * std::pow(4., -2. / 3.), 1e-12);
}

TEST(CalibrationSweep, CacheKeyIgnoresOnlyStepLimits)
{
  // A case that finished under one step limit is what any limit it fits in computes; a
  // tolerance or a material constant is not.
  const std::string key = R"({"Mesh":{"Global refinements":"2"},"Time stepping":{"Error tolerance":"0.0002",)"
                          R"("Maximum number of steps":"20000","Checkpoint interval":"25"}})";
  const std::string more_steps = R"({"Mesh":{"Global refinements":"2"},"Time stepping":{"Error tolerance":"0.0002",)"
                                 R"("Maximum number of steps":"100000","Checkpoint interval":"100"}})";
  const std::string tighter = R"({"Mesh":{"Global refinements":"2"},"Time stepping":{"Error tolerance":"0.0001",)"
                              R"("Maximum number of steps":"20000","Checkpoint interval":"25"}})";
  const std::string finer = R"({"Mesh":{"Global refinements":"3"},"Time stepping":{"Error tolerance":"0.0002",)"
                            R"("Maximum number of steps":"20000","Checkpoint interval":"25"}})";
  EXPECT_TRUE(fem_keys_match(key, key));
  EXPECT_TRUE(fem_keys_match(key, more_steps));
  EXPECT_FALSE(fem_keys_match(key, tighter));
  EXPECT_FALSE(fem_keys_match(key, finer));
  EXPECT_FALSE(fem_keys_match("not json", key));
}

TEST(CalibrationSweep, CacheKeyHoldsTheDissolvedSurfaceMeshOnlyWhenOn)
{
  // Off (the default), the key is the one of cases cached before the setting existed; on, the
  // cases are other computations.
  dealii::ParameterHandler prm;
  CalibrationInput input;
  input.add_parameters(prm);
  const std::string off = fem_key(prm);
  EXPECT_EQ(off.find("Follow dissolved surface"), std::string::npos);
  EXPECT_EQ(off.find("Surface update"), std::string::npos);
  EXPECT_NE(off.find("Elements per contact radius"), std::string::npos);
  prm.enter_subsection("Mesh");
  prm.set("Follow dissolved surface", "true");
  prm.leave_subsection();
  const std::string on = fem_key(prm);
  EXPECT_NE(on.find("Follow dissolved surface"), std::string::npos);
  EXPECT_NE(on.find("Surface update"), std::string::npos);
  EXPECT_FALSE(fem_keys_match(off, on));
}

#include "../mpi_test_main.h"
