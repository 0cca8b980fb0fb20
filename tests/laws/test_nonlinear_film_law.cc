// The nonlinear-film law (laws/nonlinear_film_rate_law.h): eq. 7 at small driving force, the
// film balance it solves, its two limits (the dissolution-controlled rate of eq. 7, and the
// diffusion-controlled rate with the excess concentration c0 (e^X - 1) instead of c0 X), its
// selection by name with eq7's entries, its law file, and the trajectory fit of its coefficients
// from a stand-in "FEM" made with the law itself.
#include "../../calibration/calibrated_law.h"
#include "../../calibration/convergence_time_fit.h"
#include "../../common/input_error.h"
#include "../../laws/effective_flat_geometry.h"
#include "../../laws/nonlinear_film_rate_law.h"
#include "../../laws/stress_shape_nonlinear_film_rate_law.h"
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

  /// The force on a contact of radius a whose mean stress has the driving force X.
  double force_for_driving_force(const ContactKinetics &k, double X, double a)
  {
    return X / k.stress_to_driving_force() * pi * a * a;
  }
}  // namespace

TEST(NonlinearFilmLaw, IsEq7AtSmallDrivingForceAndBalancesReactionAndFilm)
{
  const Eq7RateLaw eq7(0.9, 0.05);
  const NonlinearFilmRateLaw law(eq7);
  for (const double fr : {1., 1e-2, 1e-3})
    for (const double a : {2e-6, 1e-5, 3e-5})
      {
        const ContactKinetics k = quartz.kinetics(873., fr);
        // X = 1e-6: linear to O(X).
        const double N_small = force_for_driving_force(k, 1e-6, a);
        EXPECT_NEAR(law.convergence_rate(k, N_small, a) / eq7.convergence_rate(k, N_small, a), 1., 2e-6);
        const double R_d = eq7.alpha / k.dissolution_rate_Ks,
                     R_f = eq7.beta * k.solid_density * a * a / (k.fluid_density * k.interface_diffusivity_Z);
        for (const double X : {0.3, 3., 15.})
          {
            const double N = force_for_driving_force(k, X, a), theta = law.film_concentration_log(k, X, a);
            ASSERT_GT(theta, 0.);
            ASSERT_LT(theta, X);
            // the balance of the two fluxes, and the rate of either side
            EXPECT_NEAR((X - theta) / R_d / (std::expm1(theta) / R_f), 1., 1e-12) << X << " " << fr << " " << a;
            EXPECT_NEAR(law.convergence_rate(k, N, a) / (k.dissolution_rate_Ks * (X - theta) / eq7.alpha), 1., 1e-9);
            // the film carries more than linearised: the law is never slower than eq. 7
            EXPECT_GE(law.convergence_rate(k, N, a), eq7.convergence_rate(k, N, a) * (1. - 1e-12));
          }
      }
}

TEST(NonlinearFilmLaw, DissolutionAndDiffusionControlledLimits)
{
  const NonlinearFilmRateLaw law(Eq7RateLaw(1.3, 0.2));
  const double a = 1e-5;
  // Z -> infinity: eq. 7's K_s X / alpha.
  ContactKinetics fast = quartz.kinetics(873., 1.);
  fast.interface_diffusivity_Z *= 1e12;
  const double N = force_for_driving_force(fast, 4., a);
  EXPECT_NEAR(law.convergence_rate(fast, N, a) / (fast.dissolution_rate_Ks * 4. / 1.3), 1., 1e-8);
  // K_s -> infinity: rho_f Z (e^X - 1) / (beta rho_s a^2), the film at equilibrium with the stress.
  ContactKinetics slow = quartz.kinetics(873., 1e-3);
  slow.dissolution_rate_Ks *= 1e12;
  for (const double X : {0.5, 4., 12.})
    {
      const double n = force_for_driving_force(slow, X, a);
      const double expected =
        slow.fluid_density * slow.interface_diffusivity_Z * std::expm1(X) / (0.2 * slow.solid_density * a * a);
      EXPECT_NEAR(law.convergence_rate(slow, n, a) / expected, 1., 1e-6) << X;
    }
  EXPECT_EQ(law.convergence_rate(slow, 0., a), 0.);
  EXPECT_THROW(NonlinearFilmRateLaw(Eq7RateLaw(1., 0.125, 1., 2.)), InputError);
}

TEST(NonlinearFilmLaw, IsChosenByNameWithEq7sEntriesAndItsLawFileRoundTrips)
{
  RateLawParameters p;
  dealii::ParameterHandler prm;
  p.add_parameters(prm);
  prm.parse_input_from_string("subsection Rate law\n set Model = eq7 nonlinear film\n set Alpha = 0.8\n"
                              " set Beta = 0.04\nend\n");
  const auto law = create_rate_law(p);
  const auto *n = dynamic_cast<const NonlinearFilmRateLaw *>(law.get());
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->eq7.alpha, 0.8);
  EXPECT_EQ(n->eq7.beta, 0.04);
  const auto back = rate_law_from_json(rate_law_json(*law), "test");
  EXPECT_EQ(rate_law_json(*back), rate_law_json(*law));

  Eq7FitResult fit;
  fit.alpha = 1.1;
  fit.beta = 0.02;
  fit.law = std::make_shared<NonlinearFilmRateLaw>(Eq7RateLaw(1.1, 0.02));
  fit.coefficients = {{"Alpha", 1.1}, {"Beta", 0.02}};
  fit.coefficient_errors = {{"Alpha", 0.01}, {"Beta", 0.001}};
  const nlohmann::json j =
    calibrated_law_json(fit, ValidityRanges(), nlohmann::json::object(), EffectiveFlatGeometry(0.69));
  EXPECT_EQ(j["rate_law"]["model"], "eq7 nonlinear film");
  std::ofstream("nonlinear_film_law.json") << j.dump(2);
  const auto read = read_fitted_law("nonlinear_film_law.json");
  EXPECT_EQ(read->name(), "eq7 nonlinear film");
  EXPECT_EQ(rate_law_parameter(*read, "Beta"), 0.02);
  // plain eq. 7 must not read it (it would drop the nonlinear film)
  EXPECT_THROW(Eq7RateLaw::from_calibrated_file("nonlinear_film_law.json", "Rate law/Coefficients file"), InputError);
}

// The shipped law of the paper's study reads as its form, and its ranges cover the study: its
// conditions and the extreme contacts of its 3-D packs at the start and at 14 % strain
// (docs/calibrated_laws.md, "The law of the paper's study").
TEST(NonlinearFilmLaw, ShippedStudyLawCoversTheStudy)
{
  const auto law = read_fitted_law(PSCREEP_SOURCE_DIR "/examples/calibrated/quartz_study.json");
  EXPECT_EQ(law->name(), "eq7 stress shape nonlinear film");
  const ValidityRanges &v = law->validity;
  ASSERT_TRUE(v.known);
  for (const double T : {773., 873., 973.})
    for (const double fr : {1e-3, 1.})
      for (const double R : {19.92e-6, 39.83e-6, 79.7e-6})
        EXPECT_TRUE(v.conditions_outside(T, fr, R).empty()) << T << " K, f_r " << fr << ", R " << R;
  // (N, a) of the smallest start contact (20 um pack), the largest wall flat (80 um pack at
  // 14 %) and the lowest end stress (40 MPa).
  EXPECT_FALSE(v.contact_outside(1e-4, 0.378e-6));
  EXPECT_FALSE(v.contact_outside(3.17, 63.1e-6));
  EXPECT_FALSE(v.contact_outside(2.73e7 * pi * 30e-6 * 30e-6, 30e-6));
  EXPECT_TRUE(v.contact_outside(3.17, 70e-6));  // a flat beyond the FEM's
}

TEST(NonlinearFilmLaw, TrajectoryFitRecoversItsCoefficientsFromAStandIn)
{
  // "FEM" = the law itself (alpha 1.1, beta 0.02) along Digby and the effective flat, to
  // Delta u = 0.05 R, at 0.1 and 1.5 N with both films; the fit starts from eq. 7's defaults.
  const NonlinearFilmRateLaw truth(Eq7RateLaw(1.1, 0.02));
  const EffectiveFlatGeometry geometry(0.69);
  std::vector<ConvergenceTimes> data;
  for (const CalibrationCase &c :
       case_matrix({ContactFamily::grain_grain}, {40e-6}, {0.1, 1.5}, {0.}, {873.}, {1., 1e-3}))
    {
      data.push_back(convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9, geometry), quartz,
                                       12, false, default_contact_law(), geometry));
      data.back().levels.erase(data.back().levels.begin());  // the stand-in's interpolation at 1 %
      data.back().fem_times.erase(data.back().fem_times.begin());
    }
  Eq7FitParameters s;
  s.law = std::make_shared<NonlinearFilmRateLaw>(Eq7RateLaw());
  const Eq7FitResult r = fit_eq7_to_convergence_times(data, s);
  EXPECT_NEAR(r.alpha / 1.1, 1., 2e-3);
  EXPECT_NEAR(r.beta / 0.02, 1., 2e-3);
  EXPECT_EQ(r.law->name(), "eq7 nonlinear film");
  EXPECT_LT(r.max_abs_residual, 2e-3);
  // plain eq. 7 cannot follow the force dependence of the same data
  s.law = nullptr;
  EXPECT_GT(fit_eq7_to_convergence_times(data, s).max_abs_residual, 0.02);
}

TEST(NonlinearFilmLaw, TheDiscFilmIsTheUniformDiscsBesselRateAndGrowsAsTheRadius)
{
  // w = 1, alpha = 1, beta = 1/8 at X -> 0: the linearised uniformly loaded disc, whose mean rate
  // is K_s X 2 I1(ka) / (ka I0(ka)), k^2 = rho_s K_s / (rho_f Z) (docs/physics.md, eq. 7), where
  // eq. 7 is its Pade form 1 / (1 + (ka)^2 / 8).
  const Eq7RateLaw eq7;
  const NonlinearFilmRateLaw disc(eq7, 1.), pade(eq7), mixed(eq7, 0.6);
  const double X = 1e-7;
  for (const double fr : {1., 1e-2, 1e-3})
    {
      const ContactKinetics k = quartz.kinetics(873., fr);
      const double wavenumber =
        std::sqrt(k.solid_density * k.dissolution_rate_Ks / (k.fluid_density * k.interface_diffusivity_Z));
      for (const double a : {1e-7, 1e-6, 5e-6, 2e-5, 4e-5})
        {
          const double ka = wavenumber * a, K = k.dissolution_rate_Ks * X;
          const double bessel = 2. * std::cyl_bessel_i(1., ka) / (ka * std::cyl_bessel_i(0., ka));
          EXPECT_NEAR(disc.rate_at_driving_force(k, X, a) / (K * bessel), 1., 1e-6) << ka;
          EXPECT_NEAR(pade.rate_at_driving_force(k, X, a) / (K / (1. + ka * ka / 8.)), 1., 1e-6) << ka;
          // the mix lies between, w = 0 is eq. 7's film bitwise
          EXPECT_GE(mixed.rate_at_driving_force(k, X, a), pade.rate_at_driving_force(k, X, a) * (1. - 1e-12));
          EXPECT_LE(mixed.rate_at_driving_force(k, X, a), disc.rate_at_driving_force(k, X, a) * (1. + 1e-12));
          EXPECT_EQ(NonlinearFilmRateLaw(eq7, 0.).rate_at_driving_force(k, 3., a),
                    pade.rate_at_driving_force(k, 3., a));
        }
    }
  // the rim layer: once ka >> 1 the film resistance grows as a (the rate at a fixed X falls as
  // 1/a), eq. 7's as a^2; and K_s -> infinity leaves no disc resistance (the rate grows without bound)
  ContactKinetics slow = quartz.kinetics(873., 1e-3);
  slow.dissolution_rate_Ks *= 1e8;
  const double r1 = disc.rate_at_driving_force(slow, 2., 2e-5), r2 = disc.rate_at_driving_force(slow, 2., 4e-5);
  EXPECT_NEAR(r1 / r2, 2., 2e-3);
  EXPECT_NEAR(pade.rate_at_driving_force(slow, 2., 2e-5) / pade.rate_at_driving_force(slow, 2., 4e-5), 4., 4e-3);
  // continuous where the series (kappa < 0.1) and the asymptotic form (kappa > 700) take over
  const ContactKinetics k = quartz.kinetics(873., 1e-3);
  const double wavenumber =
    std::sqrt(k.solid_density * k.dissolution_rate_Ks / (k.fluid_density * k.interface_diffusivity_Z));
  for (const double kappa : {0.1, 700.})
    {
      const double a = kappa / wavenumber;  // kappa^2 = 8 R_f/R_d = (ka)^2 at alpha = 1, beta = 1/8
      EXPECT_NEAR(disc.rate_at_driving_force(k, X, a * (1. - 1e-9)) / disc.rate_at_driving_force(k, X, a * (1. + 1e-9)),
                  1., 1e-8)
        << kappa;
    }
  EXPECT_THROW(NonlinearFilmRateLaw(eq7, 1.5), InputError);
  EXPECT_THROW(NonlinearFilmRateLaw(eq7, -0.1), InputError);
  // the JSON: no entry at w = 0 (law files written before it read the same), the value otherwise
  EXPECT_FALSE(rate_law_json(pade).contains("disc_film_fraction"));
  const auto back = rate_law_from_json(rate_law_json(mixed), "test");
  EXPECT_EQ(rate_law_parameter(*back, "Disc film fraction"), 0.6);
  const auto combined =
    rate_law_from_json({{"model", "eq7 stress shape nonlinear film"}, {"disc_film_fraction", 0.6}}, "test");
  EXPECT_EQ(rate_law_parameter(*combined, "Disc film fraction"), 0.6);
  EXPECT_EQ(rate_law_json(*rate_law_from_json(rate_law_json(*combined), "test")), rate_law_json(*combined));
}

TEST(NonlinearFilmLaw, TheFitRecoversTheStressShapeDiscFilmLawOnPreparedFlatsFromAStandIn)
{
  // "FEM" = eq7 stress shape nonlinear film with m = 3 and w = 0.6 (alpha 1.05, beta 0.18,
  // s_H 1.43) along Digby and the effective flat phi = 0.69 whose law flat counts half a prepared
  // flat's area: Hertz starts and flats of 2 um, both films, to Delta u = 0.05 R. The fit of the
  // same form from its default coefficients gives them back; with the prepared flat counted in
  // full (the geometry's default) it cannot.
  const StressShapeNonlinearFilmRateLaw truth(Eq7RateLaw(1.05, 0.18), 1.43, 2., 3., 0.6);
  const EffectiveFlatGeometry geometry(0.69, 0.5), full(0.69);
  auto data_with = [&](const FlatGeometry &model) {
    std::vector<ConvergenceTimes> data;
    for (const CalibrationCase &c :
         case_matrix({ContactFamily::grain_grain}, {40e-6}, {0.5}, {0., 2e-6}, {873.}, {1., 1e-3}))
      {
        data.push_back(convergence_times(c, pscreep_test::eq7_stand_in(c, quartz, truth, 0.05, 1e-9, geometry), quartz,
                                         12, false, default_contact_law(), model));
        data.back().levels.erase(data.back().levels.begin());  // the stand-in's interpolation at 1 %
        data.back().fem_times.erase(data.back().fem_times.begin());
      }
    return data;
  };
  Eq7FitParameters s;
  s.law = std::make_shared<StressShapeNonlinearFilmRateLaw>(Eq7RateLaw(), 1.5, 2., 3., 0.6);
  const Eq7FitResult r = fit_eq7_to_convergence_times(data_with(geometry), s);
  ASSERT_EQ(r.coefficients.size(), 3u);
  EXPECT_NEAR(r.alpha / 1.05, 1., 2e-3);
  EXPECT_NEAR(r.beta / 0.18, 1., 2e-3);
  EXPECT_NEAR(rate_law_parameter(*r.law, "Hertz shape factor") / 1.43, 1., 2e-3);
  EXPECT_EQ(rate_law_parameter(*r.law, "Disc film fraction"), 0.6);  // kept, not fitted
  EXPECT_EQ(rate_law_parameter(*r.law, "Shape decay exponent"), 3.);
  EXPECT_LT(r.max_abs_residual, 2e-3);
  EXPECT_GT(fit_eq7_to_convergence_times(data_with(full), s).max_abs_residual, 0.01);
}
