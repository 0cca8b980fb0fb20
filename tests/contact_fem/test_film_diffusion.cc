// Part 2 transport verification: eq. 4 with eq. 3 on the contact disc.
//  (a) uniform stress, linearised ln: the Bessel solution theta = X (1 - I0(kr)/I0(ka)),
//      mean rate K_s X 2 I1(ka)/(ka I0(ka)), to 1e-4 relative after mesh convergence;
//  (b) mass balance: integral of J over the disc = solute flux out of the rim, 1e-6 relative,
//      for the full nonlinear problem with Omega sigma/kT up to 100;
//  (c) fast diffusion -> dissolution-controlled rate K_s <X>; slow diffusion -> the
//      diffusion-controlled rate 8 rho_f Z <X> / (rho_s a^2) of a stress vanishing at the rim.
#include "../../contact_fem/film_diffusion.h"

#include <gsl/gsl_sf_bessel.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;
using namespace pscreep::contact_fem;

namespace
{
  const double a = 5e-6;  // m

  ContactKinetics kinetics_with_ka(double ka)
  {
    ContactKinetics k = Material().kinetics(873., 1.);
    // k^2 = rho_s K_s / (rho_f Z)
    k.interface_diffusivity_Z = k.solid_density * k.dissolution_rate_Ks * a * a / (k.fluid_density * ka * ka);
    return k;
  }

  std::vector<double> nodes(unsigned int n)
  {
    std::vector<double> r;
    for (unsigned int i = 0; i <= n; ++i) r.push_back(a * i / n);
    return r;
  }

  /// Hertz-like driving force X0 sqrt(1 - r^2/a^2) or parabolic X0 (1 - r^2/a^2).
  std::vector<double> driving(const std::vector<double> &r, double X0, bool parabolic)
  {
    std::vector<double> X;
    for (const double x : r)
      X.push_back(parabolic ? X0 * (1. - x * x / (a * a)) : X0 * std::sqrt(std::max(0., 1. - x * x / (a * a))));
    return X;
  }
}  // namespace

TEST(FilmDiffusion, BesselUniformStressLinearised)
{
  for (const double ka : {0.5, 2., 6.})
    {
      const ContactKinetics k = kinetics_with_ka(ka);
      FilmTransportParameters s;
      s.linearised = true;
      const FilmDiffusion film(k, s);
      const double X = 20.;
      double previous = 1.;
      for (const unsigned int n : {50u, 200u, 800u})
        {
          const std::vector<double> r = nodes(n);
          const FilmSolution sol = film.solve(r, std::vector<double>(r.size(), X));
          const double exact_rate = k.dissolution_rate_Ks * X * 2. * gsl_sf_bessel_I1(ka) / (ka * gsl_sf_bessel_I0(ka));
          const double rate_error = std::abs(sol.mean_thickness_rate(k.solid_density) / exact_rate - 1.);
          double theta_error = 0.;
          for (std::size_t i = 0; i < r.size(); ++i)
            theta_error =
              std::max(theta_error,
                       std::abs(sol.theta[i] - X * (1. - gsl_sf_bessel_I0(ka * r[i] / a) / gsl_sf_bessel_I0(ka))) / X);
          std::printf("ka = %3.1f  nodes %4u  mean-rate error %.3e  max theta error / X %.3e  Newton %u\n", ka, n,
                      rate_error, theta_error, sol.newton_iterations);
          EXPECT_LT(rate_error, previous);  // converges with the mesh
          previous = rate_error;
          if (n == 800u)
            {
              EXPECT_LT(rate_error, 1e-4);
              EXPECT_LT(theta_error, 1e-4);
            }
        }
    }
}

TEST(FilmDiffusion, MassBalanceNonlinearUpToX100)
{
  for (const double ka : {0.1, 2., 20.})
    for (const double X0 : {0., 1., 30., 100.})
      {
        const ContactKinetics k = kinetics_with_ka(ka);
        const FilmDiffusion film(k);
        const std::vector<double> r = nodes(200);
        const FilmSolution sol = film.solve(r, driving(r, X0, false));
        const double scale = std::max(std::abs(sol.dissolution_rate), 1e-300);
        std::printf("ka = %4.1f  X0 = %5.1f  Newton %2u  int J dA = %.6e kg/s  rim flux %.6e  (gradient flux %.4e)\n",
                    ka, X0, sol.newton_iterations, sol.dissolution_rate, sol.rim_flux, sol.rim_flux_gradient);
        if (X0 == 0.) EXPECT_EQ(sol.dissolution_rate, 0.);
        else
          {
            EXPECT_LT(std::abs(sol.rim_flux - sol.dissolution_rate) / scale, 1e-6);
            EXPECT_GT(sol.dissolution_rate, 0.);
            // c <= c0 e^X (dissolution never drives c above local equilibrium)
            for (std::size_t i = 0; i < r.size(); ++i) EXPECT_LE(sol.theta[i], X0 * (1. + 1e-9));
          }
      }
}

TEST(FilmDiffusion, FastAndSlowDiffusionLimits)
{
  const std::vector<double> r = nodes(400);
  for (const bool parabolic : {false, true})
    {
      const std::vector<double> X = driving(r, 20., parabolic);
      // <X> over the disc: 2/3 X0 (Hertz-like), X0/2 (parabolic)
      const double X_mean = parabolic ? 10. : 20. * 2. / 3.;
      double previous = 1.;
      for (const double ka : {0.1, 0.01, 0.001})
        {
          const ContactKinetics k = kinetics_with_ka(ka);
          const double rate = FilmDiffusion(k).solve(r, X).mean_thickness_rate(k.solid_density);
          const double e = std::abs(rate / (k.dissolution_rate_Ks * X_mean) - 1.);
          std::printf("fast: ka = %g, %s: rate / (K_s <X>) - 1 = %.3e\n", ka, parabolic ? "parabolic" : "Hertz", e);
          EXPECT_LT(e, previous);
          previous = e;
        }
      EXPECT_LT(previous, 1e-3);
    }
  // Slow diffusion, stress vanishing smoothly at the rim: local equilibrium theta -> X inside,
  // and the rate is the rim flux 4 pi rho_f Z X0. In the nonlinear problem the film
  // diffusivity is Z c/c0 = Z e^theta, so "slow" needs k a >> e^(X0/2): X0 = 0.5 here, and
  // the linearised problem with X0 = 20.
  for (const bool linearised : {false, true})
    {
      const double X0 = linearised ? 20. : 0.5;
      const std::vector<double> fine = nodes(4000);  // resolves the rim layer of width a/(ka)
      const std::vector<double> X = driving(fine, X0, true);
      FilmTransportParameters s;
      s.linearised = linearised;
      double previous = 1.;
      for (const double ka : {10., 100., 1000.})
        {
          const ContactKinetics k = kinetics_with_ka(ka);
          const double rate = FilmDiffusion(k, s).solve(fine, X).mean_thickness_rate(k.solid_density);
          const double diffusion_controlled =
            8. * k.fluid_density * k.interface_diffusivity_Z * (X0 / 2.) / (k.solid_density * a * a);
          const double e = std::abs(rate / diffusion_controlled - 1.);
          std::printf("slow (%s, X0 = %g): ka = %g: rate / (8 rho_f Z <X> / rho_s a^2) - 1 = %.3e\n",
                      linearised ? "linearised" : "nonlinear", X0, ka, e);
          EXPECT_LT(e, previous);
          previous = e;
        }
      EXPECT_LT(previous, 0.005);  // the rim layer gives an O(1/(ka)) correction
    }
}
