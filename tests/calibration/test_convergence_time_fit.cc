// The trajectory fit: the quadrature of the one-contact model against the ODE integration the
// DEM and the chain use, recovery of known coefficients from a stand-in "FEM" (eq. 7 along
// Digby and the cap geometry), and held-out validation cases that never enter the fit.
#include "../../calibration/calibration_fit.h"
#include "../../laws/eq7_rate_law.h"
#include "../../calibration/convergence_path.h"
#include "../../calibration/convergence_time_fit.h"
#include "../../calibration/report_writer.h"
#include "../../common/input_error.h"
#include "../../common/parameters.h"
#include "eq7_stand_in.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;

namespace
{
  const Material quartz;
  const Eq7RateLaw truth(1.4, 0.09);

  std::vector<CalibrationCase> matrix()
  {
    return case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0., 1e-6},
                       {773., 873.}, {1., 1e-3});
  }
}  // namespace

TEST(ConvergencePath, QuadratureMatchesTheOdeIntegration)
{
  // The same model two ways: the ODE d(Delta u)/dt = rate(a(Delta u)) (integrate_eq7_trajectory,
  // relative tolerance 1e-10) and the quadrature, compared at the ODE's own steps (between
  // its steps, the interpolation of the ODE's output errs by up to 5e-4 early on): 3e-5.
  for (const CalibrationCase &c : matrix())
    {
      const Eq7Trajectory ode = integrate_eq7_trajectory(c.conditions, quartz, truth, 0.05 * 40e-6, 1e-10);
      const ConvergencePath path(c.conditions, quartz, ode.convergence.back());
      const std::size_t n = ode.time.size();
      for (std::size_t k : {n / 10, n / 3, n / 2, n - 1})
        EXPECT_NEAR(path.times_to_convergence(truth, {ode.convergence[k]})[0] / ode.time[k], 1., 3e-5)
          << c.id() << " step " << k << " of " << n;
      EXPECT_EQ(path.times_to_convergence(truth, {2. * ode.convergence.back()})[0], -1.);
      // the elastic approach falls as the flat grows: convergence < Delta u
      EXPECT_LT(ode.convergence.back(), ode.delta_u.back());
      EXPECT_GT(ode.convergence.back(), 0.5 * ode.delta_u.back());
    }
}

TEST(ConvergenceTimeFit, RecoversKnownCoefficientsOfAStandIn)
{
  // "FEM" = eq. 7 with alpha = 1.4, beta = 0.09 integrated as an ODE to Delta u = 0.05 R
  // (tolerance 1e-9); 16 cases in both regimes. The fit starts from (1, 1/8) and recovers the
  // coefficients to 1e-3 (the quadrature's error against the ODE, 2e-5 in time, is amplified by
  // the conditioning of the two coefficients).
  std::vector<ConvergenceTimes> data;
  for (const CalibrationCase &c : matrix())
    data.push_back(convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9), quartz, 30));
  ASSERT_EQ(data.front().levels.size(), 30u);
  EXPECT_NEAR(data.front().levels.front() / data.front().levels.back(), 0.01, 1e-12);
  const Eq7FitResult r = fit_eq7_to_convergence_times(data, Eq7FitParameters());
  EXPECT_NEAR(r.alpha / 1.4, 1., 1e-3);
  EXPECT_NEAR(r.beta / 0.09, 1., 1e-3);
  EXPECT_LT(r.max_abs_residual, 1e-3);  // the interpolation of the stand-in's ODE output between its steps
  EXPECT_EQ(r.residual_quantity, "ln time to convergence level");
  EXPECT_EQ(r.residuals.size(), 16u * 30u);
  EXPECT_TRUE(r.undetermined.empty());
}

TEST(ConvergenceTimeFit, FlagsCoefficientsTheDataDoNotDetermine)
{
  // A solution whose ln Beta has a standard error of 5 (a runaway fit: Beta = 1e8, the data do
  // not feel it) and a well-determined ln Alpha (0.01): only Beta is flagged.
  LeastSquaresResult solution;
  solution.x = {0., std::log(1e8)};
  solution.covariance = {1e-4, 0., 0., 25.};
  const PluginParameterValues unknowns{{"Alpha", 1.}, {"Beta", 0.125}};
  const Eq7FitResult r = convergence_time_fit_result(solution, unknowns, std::make_shared<Eq7RateLaw>(1., 1e8), false);
  ASSERT_EQ(r.undetermined.size(), 1u);
  EXPECT_EQ(r.undetermined.front(), "Beta");
  solution.covariance[3] = std::nan("");
  EXPECT_EQ(
    convergence_time_fit_result(solution, unknowns, std::make_shared<Eq7RateLaw>(1., 1e8), false).undetermined.size(),
    1u);
}

TEST(ConvergenceTimeFit, StandardErrorsScaleWithTheNoise)
{
  // The FEM times perturbed by +-2% (alternating): the residual rms is about 2%, and the
  // coefficients stay within a few standard errors of the truth.
  std::vector<ConvergenceTimes> data;
  for (const CalibrationCase &c : matrix())
    {
      data.push_back(convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9), quartz, 20));
      for (std::size_t j = 0; j < data.back().fem_times.size(); ++j)
        data.back().fem_times[j] *= j % 2 ? 1.02 : 1. / 1.02;
    }
  const Eq7FitResult r = fit_eq7_to_convergence_times(data, Eq7FitParameters());
  EXPECT_NEAR(r.rms_residual, std::log(1.02), 2e-3);
  EXPECT_GT(r.alpha_error, 0.);
  EXPECT_LT(std::abs(r.alpha - 1.4), 4. * r.alpha_error + 1e-3);
  EXPECT_LT(std::abs(r.beta - 0.09), 4. * r.beta_error + 1e-4);
}

TEST(CalibrationFit, ValidationCasesAreNeverFitted)
{
  // The validation "FEM" follows another law (alpha 0.3, beta 0.5): were its cases fitted, the
  // coefficients would move far from the truth of the calibration cases.
  CalibrationParameters s;
  s.samples_per_case = 20;
  s.cases =
    case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3});
  s.validation_cases = case_matrix({ContactFamily::grain_grain}, {40e-6}, {0.2}, {0.}, {873.}, {1., 1e-3});
  s.report_convergence_fractions = {0.01, 0.03};
  const Eq7RateLaw other(0.3, 0.5);
  std::vector<ContactRunSeries> series;
  for (const CalibrationCase &c : s.cases) series.push_back(pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9));
  const std::vector<ContactRunSeries> calibration_only = series;
  for (const CalibrationCase &c : s.validation_cases)
    series.push_back(pscreep_test::eq7_stand_in(c, quartz, other, 0.05, 1e-9));

  const CalibrationFit with = fit_calibration(s, series);
  EXPECT_NEAR(with.fit.alpha / 1.4, 1., 1e-3);
  EXPECT_NEAR(with.fit.beta / 0.09, 1., 1e-3);
  for (double i : with.case_index) EXPECT_LT(i, double(s.cases.size()));
  CalibrationParameters without = s;
  without.validation_cases.clear();
  const CalibrationFit alone = fit_calibration(without, calibration_only);
  EXPECT_EQ(with.fit.alpha, alone.fit.alpha);
  EXPECT_EQ(with.fit.beta, alone.fit.beta);

  // The report lists them separately: the fitted cases are matched, the held-out ones are not.
  std::filesystem::remove_all("validation_report");
  const nlohmann::json j = write_error_report("validation_report", s, series, truth);
  EXPECT_LT(j["matrix"]["eq7_calibrated"]["max_abs_time_error"].get<double>(), 1e-4);
  ASSERT_TRUE(j.contains("validation"));
  EXPECT_GT(j["validation"]["eq7_calibrated"]["max_abs_time_error"].get<double>(), 0.1);
  EXPECT_TRUE(j["validation"]["eq7_calibrated"].contains("median_abs_time_error"));
  EXPECT_EQ(j["validation"]["eq7_calibrated"]["worst_time_case"].get<std::string>().substr(0, 10), "gg_R4e-05_");
  EXPECT_EQ(j["validation_cases"].size(), 2u);
  EXPECT_EQ(j["cases"].size(), 4u);
  std::ifstream md("validation_report/report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Held-out validation cases"), std::string::npos);
  EXPECT_NE(text.find("calibrated at 0.03 R"), std::string::npos);
}

TEST(CalibrationParameters, ValidationListsFromTheCommandLine)
{
  // The lists of section Validation are set like any other (--set is read_parameters'
  // overrides); a list left empty takes the Calibration list; a held-out case that is also
  // fitted is an error.
  std::ofstream("validation_test.prm") << "subsection Calibration\n  set Film retardations = 1, 1e-3\nend\n";
  auto parse = [](const std::vector<std::string> &overrides) {
    CalibrationInput in;
    dealii::ParameterHandler prm;
    in.add_parameters(prm);
    read_parameters(prm, "validation_test.prm", overrides);
    return in.settings();
  };
  EXPECT_TRUE(parse({}).validation_cases.empty());
  const CalibrationParameters s = parse({"Validation/Forces=0.2, 1", "Validation/Contact families=grain-wall"});
  ASSERT_EQ(s.validation_cases.size(), 4u);  // 2 forces x 2 f_r
  EXPECT_EQ(s.validation_cases[0].id(), "gw_R4e-05_N0.2_a00_T873_fr1");
  EXPECT_EQ(s.all_cases().size(), s.cases.size() + 4u);
  EXPECT_THROW(parse({"Validation/Forces=0.5"}), InputError);
  EXPECT_THROW(parse({"Validation/Temperatures=5000"}), InputError);
}
