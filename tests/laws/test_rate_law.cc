// Eq. 7: dissolution- and diffusion-controlled limits, the series combination, the Bessel
// origin of beta = 1/8, and reading a calibrated coefficients file.
#include "../../common/input_error.h"
#include "../../common/parameters.h"
#include "../../laws/eq7_rate_law.h"

#include <gsl/gsl_sf_bessel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace pscreep;
using namespace pscreep::laws;

namespace
{
  const Material quartz;
  const double N = 0.5, a = 10e-6;
}  // namespace

TEST(Eq7, DissolutionControlledLimit)
{
  // Z -> infinity: rate -> K_s X / alpha.
  ContactKinetics k = quartz.kinetics(873., 1.);
  k.interface_diffusivity_Z *= 1e12;
  const Eq7RateLaw law(1.3, 0.125, 1.);
  const double X = k.stress_to_driving_force() * N / (pi * a * a);
  EXPECT_NEAR(law.convergence_rate(k, N, a) / (k.dissolution_rate_Ks * X / 1.3), 1., 1e-8);
}

TEST(Eq7, DiffusionControlledLimit)
{
  // K_s -> infinity: rate -> rho_f Z X / (beta rho_s a^2).
  ContactKinetics k = quartz.kinetics(873., 1e-3);
  k.dissolution_rate_Ks *= 1e12;
  const Eq7RateLaw law(1., 0.2, 1.);
  const double X = k.stress_to_driving_force() * N / (pi * a * a);
  const double expected = k.fluid_density * k.interface_diffusivity_Z * X / (0.2 * k.solid_density * a * a);
  EXPECT_NEAR(law.convergence_rate(k, N, a) / expected, 1., 1e-8);
}

TEST(Eq7, ResistancesInSeriesAndMultiplier)
{
  const ContactKinetics k = quartz.kinetics(873., 1e-3);
  const Eq7RateLaw law(1., 0.125, 2.5);
  const double r1 = law.dissolution_controlled_rate(k, N, a), r2 = law.diffusion_controlled_rate(k, N, a);
  EXPECT_NEAR(law.convergence_rate(k, N, a) / (1. / (1. / r1 + 1. / r2)), 1., 1e-12);
  EXPECT_NEAR(law.convergence_rate(k, N, a) / Eq7RateLaw(1., 0.125, 1.).convergence_rate(k, N, a), 2.5, 1e-12);
  EXPECT_EQ(law.convergence_rate(k, 0., a), 0.);
}

TEST(Eq7, DefaultBetaIsTheBesselExpansion)
{
  // Uniformly loaded disc, linearised: mean rate K_s X 2 I1(ka)/(ka I0(ka)); eq. 7 with
  // alpha = 1, beta = 1/8 is its [0/1] Pade form 1/(1 + (ka)^2/8): they agree to O((ka)^4).
  const Eq7RateLaw law;
  ContactKinetics k = quartz.kinetics(873., 1.);
  for (double ka : {0.01, 0.1, 0.3})
    {
      // choose Z so that k^2 = rho_s K_s/(rho_f Z) gives this ka
      k.interface_diffusivity_Z = k.solid_density * k.dissolution_rate_Ks * a * a / (k.fluid_density * ka * ka);
      const double X = k.stress_to_driving_force() * N / (pi * a * a);
      const double exact = k.dissolution_rate_Ks * X * 2. * gsl_sf_bessel_I1(ka) / (ka * gsl_sf_bessel_I0(ka));
      const double rel = law.convergence_rate(k, N, a) / exact - 1.;
      EXPECT_LT(std::abs(rel), std::pow(ka, 4) / 100.) << "ka = " << ka;  // exact O(x^4) term is x^4/192
      EXPECT_GT(std::abs(rel), std::pow(ka, 4) / 400.) << "the O(x^4) difference should be visible";
    }
}

TEST(Eq7, CoefficientsFile)
{
  const std::string file = "calibrated_law_test.json";
  {
    std::ofstream out(file);
    out << R"({"format": "pscreep calibrated eq. 7 law", "format_version": 1, )"
        << R"("coefficients": {"alpha": 1.7, "beta": 0.09}, "standard_errors": {}})";
  }
  RateLawParameters parameters;
  dealii::ParameterHandler prm;
  parameters.add_parameters(prm);
  read_parameters(prm, "", {"Rate law/Coefficients file=" + file, "Rate law/Rate multiplier F=3"});
  const auto created = create_rate_law(parameters);
  const auto *law = dynamic_cast<const Eq7RateLaw *>(created.get());
  ASSERT_NE(law, nullptr) << "the default Rate law/Model is eq7";
  EXPECT_EQ(law->alpha, 1.7);
  EXPECT_EQ(law->beta, 0.09);
  EXPECT_EQ(law->multiplier_F, 3.);
  EXPECT_FALSE(law->validity.known);
  EXPECT_NE(law->description().find(file), std::string::npos);

  {
    std::ofstream out(file);
    out << "{\"alpha\": 1}";
  }
  EXPECT_THROW(create_rate_law(parameters), InputError);
  std::remove(file.c_str());
  EXPECT_THROW(create_rate_law(parameters), InputError);  // missing file
  EXPECT_THROW(Eq7RateLaw(-1., 0.1, 1.), InputError);
}

TEST(Eq7, TransitionExponent)
{
  const ContactKinetics k = quartz.kinetics(873., 1e-3);
  const Eq7RateLaw one(1., 0.125, 1., 1.), two(1., 0.125, 1., 2.);
  const double r1 = one.dissolution_controlled_rate(k, N, a), r2 = one.diffusion_controlled_rate(k, N, a);
  // q = 2: 1/rate = sqrt(1/r1^2 + 1/r2^2)
  EXPECT_NEAR(two.convergence_rate(k, N, a) * std::sqrt(1. / (r1 * r1) + 1. / (r2 * r2)), 1., 1e-12);
  EXPECT_THROW(Eq7RateLaw(1., 0.1, 1., 0.), InputError);
}

TEST(Eq7, ValidityRangesWarnOrRefuse)
{
  const std::string file = "calibrated_law_validity.json";
  std::ofstream(file)
    << R"({"format": "pscreep calibrated eq. 7 law", "format_version": 1, "coefficients": {"alpha": 1.1, "beta": 0.1},
    "validity": {"temperature": [773, 873], "film_retardation": [0.001, 1],
                 "grain_radius": [2e-5, 8e-5], "contact_radius": [1e-6, 3e-5],
                 "mean_stress": [1e7, 5e9]}})";
  for (const std::string policy : {"warn", "refuse"})
    {
      RateLawParameters parameters;
      dealii::ParameterHandler prm;
      parameters.add_parameters(prm);
      read_parameters(prm, "", {"Rate law/Coefficients file=" + file, "Rate law/Validity check=" + policy});
      const auto law = create_rate_law(parameters);
      ASSERT_TRUE(law->validity.known);
      EXPECT_TRUE(check_rate_law_validity(*law, 823., 0.01, 4e-5).empty());
      EXPECT_FALSE(law->validity.contact_outside(0.5, 10e-6));
      EXPECT_TRUE(law->validity.contact_outside(0.5, 50e-6));   // a too large
      EXPECT_TRUE(law->validity.contact_outside(1e-4, 20e-6));  // mean stress too small
      if (policy == "warn")
        {
          const auto v = check_rate_law_validity(*law, 973., 0.01, 4e-5);
          ASSERT_EQ(v.size(), 1u);
          EXPECT_NE(v[0].find("temperature"), std::string::npos);
        }
      else EXPECT_THROW(check_rate_law_validity(*law, 973., 0.01, 4e-5), InputError);
    }
  std::remove(file.c_str());
}

TEST(RateLawRegistry, DefaultsAndUnknownModel)
{
  RateLawParameters parameters;
  dealii::ParameterHandler prm;
  parameters.add_parameters(prm);
  read_parameters(prm, "", {});
  const auto law = create_rate_law(parameters);
  const auto *eq7 = dynamic_cast<const Eq7RateLaw *>(law.get());
  ASSERT_NE(eq7, nullptr);
  EXPECT_TRUE(eq7->has_default_coefficients());
  EXPECT_EQ(eq7->alpha, 1.);
  EXPECT_EQ(eq7->beta, 0.125);
  EXPECT_EQ(law->description(), Eq7RateLaw().description());
  EXPECT_THROW(read_parameters(prm, "", {"Rate law/Model=no such law"}), InputError);
}
