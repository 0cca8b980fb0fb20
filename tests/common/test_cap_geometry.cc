// Cap geometry of dissolved grains against independent formulas.
#include "../../common/cap_geometry.h"
#include "../../common/material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace pscreep::cap_geometry;

TEST(CapGeometry, EqualRadiiFormula)
{
  const double r = 40e-6;
  for (double h0 : {79.99e-6, 79e-6, 70e-6, 50e-6})
    EXPECT_NEAR(flat_radius_grain_grain(r, r, h0) / std::sqrt(r * r - 0.25 * h0 * h0), 1., 1e-12);
}

TEST(CapGeometry, IntersectionCircleLiesOnBothSpheres)
{
  // The rim of the flat, at axial distance x from centre i, is on both spheres.
  for (double ri : {30e-6, 40e-6})
    for (double rj : {35e-6, 47e-6})
      for (double overlap : {1e-9, 1e-7, 2e-6, 8e-6})
        {
          const double h0 = ri + rj - overlap;
          const double a0 = flat_radius_grain_grain(ri, rj, h0);
          const double x = (h0 * h0 + ri * ri - rj * rj) / (2. * h0);
          EXPECT_NEAR((x * x + a0 * a0) / (ri * ri), 1., 1e-12);
          EXPECT_NEAR(((h0 - x) * (h0 - x) + a0 * a0) / (rj * rj), 1., 1e-12);
          EXPECT_NEAR(centre_distance_grain_grain(ri, rj, a0) / h0, 1., 1e-12);
        }
}

TEST(CapGeometry, WallAndLimits)
{
  const double r = 40e-6;
  EXPECT_NEAR(flat_radius_grain_wall(r, 39e-6), std::sqrt(40. * 40. - 39. * 39.) * 1e-6, 1e-18);
  EXPECT_NEAR(centre_distance_grain_wall(r, 9.4e-6), std::sqrt(r * r - 9.4e-6 * 9.4e-6), 1e-18);
  EXPECT_EQ(flat_radius_grain_wall(r, 41e-6), 0.);
  EXPECT_EQ(flat_radius_grain_grain(r, r, 81e-6), 0.);
  EXPECT_THROW(flat_radius_grain_grain(40e-6, 10e-6, 20e-6), std::domain_error);
}

TEST(CapGeometry, CapVolumeByQuadrature)
{
  // Volume of the cap cut off at distance d = sqrt(r^2 - a0^2) from the centre:
  // integral of pi (r^2 - z^2) dz from d to r, by the midpoint rule.
  const double r = 40e-6, a0 = 12e-6, d = std::sqrt(r * r - a0 * a0);
  const int n = 20000;
  double v = 0.;
  for (int i = 0; i < n; ++i)
    {
      const double z = d + (i + 0.5) * (r - d) / n;
      v += pscreep::pi * (r * r - z * z) * (r - d) / n;
    }
  EXPECT_NEAR(cap_volume(r, a0) / v, 1., 1e-8);
}
