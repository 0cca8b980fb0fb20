// Part 1, full study (label heavy): mesh convergence toward Hertz, the finite-sphere
// difference over a/R = 0.01 ... 0.5, and sigma_n at the rim of a Digby flat. Prints the
// tables of docs/contact_fem_validation.md.
#include "contact_test_utils.h"

#include <gtest/gtest.h>

using namespace contact_test;

TEST(ContactElasticConvergence, MeshConvergenceTowardHertz)
{
  const Material q;
  for (const double body : {50., 1.})
    {
      const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.);
      const double a = 0.05 * g.grain_radius;
      double previous_sigma = 1., previous_N = 1.;
      std::printf("body radius %g R, Hertz a/R = 0.05\n", body);
      for (const double n : {10., 20., 40., 80., 160.})
        {
          ElasticContact c(g, q, mesh(n, n >= 80. ? 0.1 : 0.15, body), ContactSolverParameters());
          const ElasticLoadResult r = c.solve_force(force_for_radius(g, q, a));
          const Errors e = errors(r);
          char label[64];
          std::snprintf(label, sizeof label, "elements/a %4.0f", n);
          print(label, 0.05, r, e);
          // The stress error decreases with refinement (the approach error too, down to the
          // finite-sphere floor of the grain).
          EXPECT_LT(e.stress, previous_sigma * 1.05);
          if (body > 1.)
            {
              EXPECT_LT(std::abs(e.force_at_approach), std::max(previous_N * 1.05, 2e-3));
            }
          previous_sigma = e.stress;
          previous_N = std::abs(e.force_at_approach);
        }
      EXPECT_LT(previous_sigma, 0.01);
    }
}

TEST(ContactElasticConvergence, FiniteSphereDifference)
{
  const Material q;
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.);
  double previous = -1.;
  for (const double aR : {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5})
    {
      ElasticContact c(g, q, mesh(80., 0.1, 1.), ContactSolverParameters());
      const ElasticLoadResult r = c.solve_force(force_for_radius(g, q, aR * g.grain_radius));
      const Errors e = errors(r);
      print("grain vs Hertz", aR, r, e);
      if (aR <= 0.1)
        {
          EXPECT_LT(std::abs(e.radius), 0.01);
        }
      if (aR <= 0.05)
        {
          EXPECT_LT(std::abs(e.force_at_approach), 0.02);
        }
      // Hertz is the a/R -> 0 limit: the difference grows monotonically with a/R.
      EXPECT_GT(e.force_at_approach, previous - 2e-3);
      previous = e.force_at_approach;
    }
}

TEST(ContactElasticConvergence, DigbyRimOfTheFlat)
{
  const Material q;
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.1 * 40e-6);
  for (const double n : {25., 50., 100.})
    {
      ElasticContact c(g, q, mesh(n, 0.1, 50.), ContactSolverParameters());
      const ElasticLoadResult r = c.solve_force(force_for_radius(g, q, 1.5 * g.initial_flat_radius));
      const Errors e = errors(r);
      // sigma_n at the rim of the flat (r = a0): the slope discontinuity of the profile gives a
      // logarithmic peak whose height grows slowly with refinement.
      double peak = 0., r_peak = 0.;
      for (std::size_t i = 0; i < r.r.size(); ++i)
        if (r.sigma_n[i] > peak) peak = r.sigma_n[i], r_peak = r.r[i];
      std::printf("Digby a0/R = 0.1, a = 1.5 a0, %3.0f el/a: err a %+.3f%%, err N(approach) %+.3f%%, "
                  "max sigma_n %.4g Pa at r/a0 = %.3f, sigma(0) %.4g Pa, mean %.4g Pa\n",
                  n, 100. * e.radius, 100. * e.force_at_approach, peak, r_peak / g.initial_flat_radius, r.sigma_n[0],
                  r.mean_stress);
      EXPECT_NEAR(r_peak / g.initial_flat_radius, 1., 0.05);
      EXPECT_LT(std::abs(e.force_at_approach), 0.02);
    }
}
