// The contact families: modulus, equivalent radius and cap geometry of grain-grain and
// grain-wall contacts, against the formulas of docs/physics.md written out here.
#include "../../common/contact_family.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pscreep;

TEST(ContactFamily, GrainGrain)
{
  const Material q;
  const FamilyContact c{ContactFamily::grain_grain, 40e-6, 30e-6};
  EXPECT_DOUBLE_EQ(c.contact_modulus(q), q.youngs_modulus / (1. - q.poisson_ratio * q.poisson_ratio));
  EXPECT_DOUBLE_EQ(1. / c.equivalent_radius(), 0.5 * (1. / 40e-6 + 1. / 30e-6));
  // Intersection circle of the two spheres at h0: x = (h0^2 + r_i^2 - r_j^2)/(2 h0), a0^2 = r_i^2 - x^2.
  const double h0 = 69e-6, x = (h0 * h0 + 40e-6 * 40e-6 - 30e-6 * 30e-6) / (2. * h0);
  EXPECT_NEAR(c.flat_radius(h0), std::sqrt(40e-6 * 40e-6 - x * x), 1e-18);
  EXPECT_NEAR(c.centre_distance(c.flat_radius(h0)), h0, 1e-18);
  EXPECT_EQ(c.flat_radius(71e-6), 0.);  // apart
  const FamilyContact same = FamilyContact::identical_grains(ContactFamily::grain_grain, 40e-6);
  EXPECT_DOUBLE_EQ(same.equivalent_radius(), 40e-6);
  EXPECT_NEAR(same.flat_radius(79e-6), std::sqrt(40e-6 * 40e-6 - 39.5e-6 * 39.5e-6), 1e-18);
}

TEST(ContactFamily, GrainWall)
{
  const Material q;
  const FamilyContact c = FamilyContact::identical_grains(ContactFamily::grain_wall, 40e-6);
  EXPECT_TRUE(c.on_wall());
  EXPECT_DOUBLE_EQ(c.contact_modulus(q), 2. * q.youngs_modulus / (1. - q.poisson_ratio * q.poisson_ratio));
  EXPECT_DOUBLE_EQ(c.equivalent_radius(), 80e-6);
  EXPECT_NEAR(c.flat_radius(39e-6), std::sqrt(40e-6 * 40e-6 - 39e-6 * 39e-6), 1e-18);
  EXPECT_NEAR(c.centre_distance(9.4e-6), std::sqrt(40e-6 * 40e-6 - 9.4e-6 * 9.4e-6), 1e-18);
}

TEST(ContactFamily, Names)
{
  for (ContactFamily f : {ContactFamily::grain_grain, ContactFamily::grain_wall})
    EXPECT_EQ(parse_family("x", family_name(f)), f);
  EXPECT_EQ(family_name(ContactFamily::grain_wall), "grain-wall");
  EXPECT_THROW(parse_family("Contact geometry/Contact family", "grain-wal"), InputError);
}
