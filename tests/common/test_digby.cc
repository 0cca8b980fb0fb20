// Digby's law (docs/physics.md, eqs. 5-6): Hertz limit, scaling, force <-> approach round trip,
// stiffness and energy consistency, and eq. 5 written out literally.
#include "../../common/digby.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep::digby;

namespace
{
  const double E_star = 94.5e9 / (1. - 0.074 * 0.074);

  // Eq. 5 and eq. 6 exactly as written in docs/physics.md (an independent transcription).
  double eq5_literal(double E, double r, double a0, double dh)
  {
    const double a = std::sqrt(0.5 * (a0 * a0 + std::sqrt(std::pow(a0, 4) + r * r * dh * dh)));
    return E * (a * dh - 2. * std::pow(a * a - a0 * a0, 1.5) / (3. * r));
  }
}  // namespace

TEST(Digby, HertzLimitTo1e12)
{
  const double r = 40e-6;
  for (double dh : {1e-10, 1e-9, 1e-8, 1e-7, 1e-6})
    {
      const double a_hertz = std::sqrt(r * dh / 2.);
      const double N_hertz = 4. * E_star * a_hertz * a_hertz * a_hertz / (3. * r);
      EXPECT_NEAR(contact_radius(r, 0., dh) / a_hertz, 1., 1e-12);
      EXPECT_NEAR(contact_force(E_star, r, 0., dh) / N_hertz, 1., 1e-12);
      const ContactState s = state_from_force(E_star, r, 0., N_hertz);
      EXPECT_NEAR(s.approach / dh, 1., 1e-12);
      EXPECT_NEAR(s.radius / a_hertz, 1., 1e-12);
    }
}

TEST(Digby, AgreesWithLiteralEq5)
{
  const double r = 40e-6;
  for (double a0 : {0., 1e-6, 5e-6, 10e-6})
    for (double dh : {1e-9, 1e-8, 1e-7})
      EXPECT_NEAR(contact_force(E_star, r, a0, dh) / eq5_literal(E_star, r, a0, dh), 1., 1e-9)
        << "a0 = " << a0 << " dh = " << dh;
}

TEST(Digby, ForceScalesAsSSquared)
{
  const double r = 40e-6, a0 = 3e-6, dh = 2e-8;
  const double N = contact_force(E_star, r, a0, dh);
  for (double s : {1e-3, 0.1, 2., 50.})
    EXPECT_NEAR(contact_force(E_star, s * r, s * a0, s * dh) / (s * s * N), 1., 1e-12);
}

TEST(Digby, ForceApproachRoundTrip)
{
  for (double r : {20e-6, 80e-6})
    for (double a0 : {0., 0.2e-6, 2.5e-6, 9.4e-6})
      for (double N : {1e-8, 1e-4, 1e-2, 0.5, 10.})
        {
          const ContactState s = state_from_force(E_star, r, a0, N);
          EXPECT_NEAR(contact_force(E_star, r, a0, s.approach) / N, 1., 1e-12)
            << "r " << r << " a0 " << a0 << " N " << N;
          EXPECT_NEAR(contact_radius(r, a0, s.approach) / s.radius, 1., 1e-12);
          const ContactState t = state_from_approach(E_star, r, a0, s.approach);
          EXPECT_NEAR(t.force / N, 1., 1e-12);
        }
}

TEST(Digby, StiffnessAndEnergyAreConsistentDerivatives)
{
  const double r = 40e-6;
  for (double a0 : {0., 5e-6})
    for (double dh : {1e-9, 3e-8})
      {
        const double h = 1e-4 * dh;  // central differences: O(h^2) ~ 1e-8 relative
        const double dN = (contact_force(E_star, r, a0, dh + h) - contact_force(E_star, r, a0, dh - h)) / (2. * h);
        EXPECT_NEAR(normal_stiffness(E_star, r, a0, dh) / dN, 1., 1e-7);
        const double dU = (elastic_energy(E_star, r, a0, dh + h) - elastic_energy(E_star, r, a0, dh - h)) / (2. * h);
        EXPECT_NEAR(dU / contact_force(E_star, r, a0, dh), 1., 1e-7);
      }
}

TEST(Digby, CohesionlessAndEquivalentRadius)
{
  EXPECT_EQ(contact_force(E_star, 40e-6, 1e-6, -1e-9), 0.);
  EXPECT_EQ(contact_radius(40e-6, 1e-6, -1e-9), 1e-6);
  EXPECT_EQ(state_from_force(E_star, 40e-6, 1e-6, 0.).approach, 0.);
  EXPECT_DOUBLE_EQ(equivalent_radius(40e-6, 40e-6), 40e-6);
  EXPECT_DOUBLE_EQ(equivalent_radius(30e-6, 60e-6), 40e-6);  // 2/r = 1/30 + 1/60
  EXPECT_DOUBLE_EQ(equivalent_radius_wall(40e-6), 80e-6);
}
