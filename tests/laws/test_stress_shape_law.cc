// The stress-shape law (laws/stress_shape_rate_law.h): its limits against eq. 7, its selection
// by name with eq7's shared entries, its law file, and the trajectory fit of its three
// coefficients from a stand-in "FEM" made with the law itself.
#include "../../calibration/calibrated_law.h"
#include "../../calibration/convergence_time_fit.h"
#include "../../common/input_error.h"
#include "../../laws/effective_flat_geometry.h"
#include "../../laws/stress_shape_rate_law.h"
#include "../calibration/eq7_stand_in.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::calibration;

namespace
{
  const Material quartz;
}

TEST(StressShapeLaw, IsHertzShapeTimesEq7WithoutAFlatAndEq7AtAFullFlat)
{
  for (const double fr : {1., 1e-3})
    for (const double s_H : {0.75, 1.5, 2.2})
      for (const double k : {0.5, 2., 4.})
        {
          const Eq7RateLaw eq7(0.9, 0.05);
          const StressShapeRateLaw law(eq7, s_H, k);
          const ContactKinetics kin = quartz.kinetics(873., fr);
          for (const double a : {1e-6, 5e-6, 2e-5})
            {
              const double e = eq7.convergence_rate(kin, 0.5, a);
              EXPECT_NEAR(law.convergence_rate_at_flat(kin, 0.5, a, 0.) / (s_H * e), 1., 1e-12);
              EXPECT_NEAR(law.convergence_rate_at_flat(kin, 0.5, a, a) / e, 1., 1e-12);
              // in between: monotone from s_H to 1
              const double mid = law.convergence_rate_at_flat(kin, 0.5, a, 0.5 * a) / e;
              EXPECT_NEAR(mid, s_H + (1. - s_H) * std::pow(0.5, k), 1e-12);
            }
        }
  EXPECT_THROW(StressShapeRateLaw(Eq7RateLaw(), 0.), InputError);
  EXPECT_THROW(StressShapeRateLaw(Eq7RateLaw(), 1.5, -1.), InputError);
}

TEST(StressShapeLaw, IsChosenByNameAndSharesEq7sEntries)
{
  RateLawParameters p;
  dealii::ParameterHandler prm;
  p.add_parameters(prm);
  prm.parse_input_from_string("subsection Rate law\n set Model = eq7 stress shape\n set Alpha = 0.8\n set Beta = 0.04\n"
                              " set Hertz shape factor = 1.3\nend\n");
  const auto law = create_rate_law(p);
  const auto *s = dynamic_cast<const StressShapeRateLaw *>(law.get());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->eq7.alpha, 0.8);
  EXPECT_EQ(s->eq7.beta, 0.04);
  EXPECT_EQ(s->hertz_shape_factor, 1.3);
  EXPECT_EQ(s->shape_exponent, 2.);
  // and the round trip through JSON by name gives the same law
  const auto back = rate_law_from_json(rate_law_json(*law), "test");
  EXPECT_EQ(back->description(), law->description());
  EXPECT_EQ(rate_law_json(*back), rate_law_json(*law));
  // Model = eq7 with the same entries: eq. 7 with alpha 0.8, beta 0.04
  prm.parse_input_from_string("subsection Rate law\n set Model = eq7\nend\n");
  const auto eq7 = create_rate_law(p);
  EXPECT_EQ(rate_law_parameter(*eq7, "Alpha"), 0.8);
  EXPECT_EQ(rate_law_parameter(*eq7, "Beta"), 0.04);
}

TEST(StressShapeLaw, LawFileRoundTripAndRefusalUnderAnotherModel)
{
  Eq7FitResult fit;
  fit.alpha = 1.1;
  fit.beta = 0.06;
  fit.law = std::make_shared<StressShapeRateLaw>(Eq7RateLaw(1.1, 0.06), 1.4);
  fit.coefficients = {{"Alpha", 1.1}, {"Beta", 0.06}, {"Hertz shape factor", 1.4}};
  fit.coefficient_errors = {{"Alpha", 0.01}, {"Beta", 0.001}, {"Hertz shape factor", 0.02}};
  fit.n_parameters = 3;  // as the trajectory fit counts them: three unknowns, none of them q
  ValidityRanges v;
  const nlohmann::json j = calibrated_law_json(fit, v, nlohmann::json::object(), EffectiveFlatGeometry(0.69));
  EXPECT_EQ(j["rate_law"]["model"], "eq7 stress shape");
  EXPECT_EQ(j["fitted_transition_exponent"], false);
  fit.coefficients.emplace_back("Transition exponent", 1.2);
  EXPECT_EQ(
    calibrated_law_json(fit, v, nlohmann::json::object(), EffectiveFlatGeometry(0.69))["fitted_transition_exponent"],
    true);
  fit.coefficients.pop_back();
  EXPECT_EQ(j["coefficients"]["hertz_shape_factor"], 1.4);
  EXPECT_EQ(j["standard_errors"]["hertz_shape_factor"], 0.02);
  std::ofstream("shape_law.json") << j.dump(2);
  const auto law = read_fitted_law("shape_law.json");
  EXPECT_EQ(law->name(), "eq7 stress shape");
  EXPECT_EQ(rate_law_parameter(*law, "Hertz shape factor"), 1.4);
  EXPECT_EQ(rate_law_parameter(*law, "Alpha"), 1.1);
  EXPECT_EQ(law->flat_geometry->description(), EffectiveFlatGeometry(0.69).description());
  EXPECT_NE(law->source.find("shape_law.json"), std::string::npos);
  // eq7 must not read it as plain eq. 7 (it would drop the shape factor), nor the reverse
  EXPECT_THROW(Eq7RateLaw::from_calibrated_file("shape_law.json", "Rate law/Coefficients file"), InputError);
  EXPECT_THROW(read_calibrated_rate_law(PSCREEP_SOURCE_DIR "/examples/calibrated/quartz_eq7_effective_flat.json",
                                        "Rate law/Coefficients file", "eq7 stress shape", 1.),
               InputError);
  // the shipped eq. 7 files read unchanged
  for (const char *f : {"quartz_eq7.json", "quartz_eq7_effective_flat.json"})
    EXPECT_EQ(read_fitted_law(std::string(PSCREEP_SOURCE_DIR "/examples/calibrated/") + f)->name(), "eq7");
}

TEST(StressShapeLaw, TrajectoryFitRecoversItsThreeCoefficientsFromAStandIn)
{
  // "FEM" = the law itself (alpha 1.1, beta 0.06, s_H 1.4, k = 2) along Digby and the effective
  // flat phi = 0.69, as an ODE to Delta u = 0.05 R, 4 cases in both regimes; the fit starts from
  // the law's defaults (1, 0.125, 1.5).
  const StressShapeRateLaw truth(Eq7RateLaw(1.1, 0.06), 1.4);
  const EffectiveFlatGeometry geometry(0.69);
  std::vector<ConvergenceTimes> data;
  for (const CalibrationCase &c :
       case_matrix({ContactFamily::grain_grain, ContactFamily::grain_wall}, {40e-6}, {0.5}, {0.}, {873.}, {1., 1e-3}))
    {
      data.push_back(convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9, geometry), quartz,
                                       12, false, default_contact_law(), geometry));
      data.back().levels.erase(
        data.back().levels.begin());  // the stand-in's interpolation at 1 % (see test_flat_geometry)
      data.back().fem_times.erase(data.back().fem_times.begin());
    }
  Eq7FitParameters s;
  s.law = std::make_shared<StressShapeRateLaw>(Eq7RateLaw());
  const Eq7FitResult r = fit_eq7_to_convergence_times(data, s);
  ASSERT_EQ(r.coefficients.size(), 3u);
  EXPECT_EQ(r.coefficients[2].first, "Hertz shape factor");
  EXPECT_NEAR(r.alpha / 1.1, 1., 2e-3);
  EXPECT_NEAR(r.beta / 0.06, 1., 2e-3);
  EXPECT_NEAR(r.coefficients[2].second / 1.4, 1., 2e-3);
  for (const auto &e : r.coefficient_errors) EXPECT_GT(e.second, 0.) << e.first;
  EXPECT_EQ(r.law->name(), "eq7 stress shape");
  EXPECT_LT(r.max_abs_residual, 2e-3);
  // plain eq. 7 cannot follow the same data
  s.law = nullptr;
  EXPECT_GT(fit_eq7_to_convergence_times(data, s).max_abs_residual, 0.02);
}

TEST(StressShapeLaw, DecayExponentOneIsTheLawAsItWasAndOtherwiseKeepsItsLimits)
{
  // s(x) = 1 + (s_H - 1)(1 - x^k)^m: m = 1 is s_H + (1 - s_H) x^k bitwise; any m keeps s(0) = s_H
  // and s(1) = 1 and is monotone in between; with m > 1 the excess over the mean is smaller and
  // reaches 0 with zero slope at a full flat.
  const Eq7RateLaw eq7(0.9, 0.05);
  const StressShapeRateLaw plain(eq7, 1.45, 2.), one(eq7, 1.45, 2., 1.), three(eq7, 1.45, 2., 3.);
  double previous = 1.45;
  for (const double x : {0., 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.})
    {
      EXPECT_EQ(one.shape_factor(x, 1.), plain.shape_factor(x, 1.)) << x;
      const double s = three.shape_factor(x, 1.);
      EXPECT_NEAR(s, 1. + 0.45 * std::pow(1. - x * x, 3.), 1e-14) << x;
      EXPECT_LE(s, previous + 1e-15);
      EXPECT_LE(s, plain.shape_factor(x, 1.) + 1e-15);
      previous = s;
    }
  EXPECT_EQ(three.shape_factor(0., 1.), 1.45);
  EXPECT_EQ(three.shape_factor(1., 1.), 1.);
  EXPECT_THROW(StressShapeRateLaw(eq7, 1.5, 2., 0.), InputError);
  // the JSON of a law with m = 1 has no entry for it (law files written before it read the
  // same); another m round-trips by name
  EXPECT_FALSE(rate_law_json(plain).contains("shape_decay_exponent"));
  const nlohmann::json j = rate_law_json(three);
  EXPECT_EQ(j["shape_decay_exponent"], 3.);
  const auto back = rate_law_from_json(j, "test");
  EXPECT_EQ(rate_law_parameter(*back, "Shape decay exponent"), 3.);
  EXPECT_EQ(rate_law_json(*back), j);
  EXPECT_NE(back->description().find("1 + (s_H - 1)(1 - (a0/a)^k)^m"), std::string::npos) << back->description();
  EXPECT_NE(plain.description().find("s_H + (1 - s_H)(a0/a)^k: "), std::string::npos) << plain.description();
}
