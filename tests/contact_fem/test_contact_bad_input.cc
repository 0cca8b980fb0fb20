// Part 1 bad input: clear InputError, no silent wrong answer.
#include "contact_test_utils.h"

#include "../../contact_fem/surface_profile.h"
#include "../../common/input_error.h"

#include <gtest/gtest.h>

using namespace contact_test;

namespace
{
  template <typename F>
  std::string input_error(F &&f)
  {
    try
      {
        f();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }

  /// A grain meshed for contacts of a few um (zone 10 um, elements of 1 um).
  MeshRefinement small_zone()
  {
    MeshRefinement m;
    m.zone_radius = 10e-6;
    m.surface_element_size = 1e-6;
    return m;
  }
}  // namespace

TEST(ContactBadInput, NonPositiveLoad)
{
  const Material q;
  ElasticContact c(geometry(ContactFamily::grain_grain, 0.), q, mesh(), ContactSolverParameters());
  EXPECT_NE(input_error([&] { c.solve_force(0.); }).find("N"), std::string::npos);
  EXPECT_NE(input_error([&] { c.solve_force(-1.); }), "");
  EXPECT_NE(input_error([&] { c.solve_approach(-1e-9); }), "");
}

TEST(ContactBadInput, FlatNotSmallerThanGrain)
{
  const Material q;
  const std::string m = input_error(
    [&] { ElasticContact c(geometry(ContactFamily::grain_grain, 40e-6), q, mesh(), ContactSolverParameters()); });
  EXPECT_NE(m.find("Initial flat radius"), std::string::npos) << m;
}

TEST(ContactBadInput, LoadBeyondSmallStrain)
{
  const Material q;
  ElasticContact c(geometry(ContactFamily::grain_grain, 0.), q, mesh(), ContactSolverParameters());
  EXPECT_NE(input_error([&] { c.solve_force(1e3); }).find("0.5 R"), std::string::npos);
}

TEST(ContactBadInput, MeshTooCoarseForTheContact)
{
  // A grain meshed for a large contact cannot resolve a tiny one.
  const MeshRefinement m = small_zone();
  ElasticGrain grain(40e-6, 94.5e9, 0.074, m);
  grain.run();
  const SurfaceContact contact(grain);
  const std::string e = input_error([&] { contact.solve_force(sphere_profile(grain, 40e-6), 1e-4); });
  EXPECT_NE(e.find("too coarse"), std::string::npos) << e;
  // Mesh settings that cannot describe a zone.
  MeshRefinement bad = m;
  bad.surface_element_size = 5e-6;
  EXPECT_NE(input_error([&] { ElasticGrain g(40e-6, 94.5e9, 0.074, bad); }).find("surface element size"),
            std::string::npos);
}

TEST(ContactBadInput, ProfileTable)
{
  ElasticGrain grain(40e-6, 94.5e9, 0.074, small_zone());
  grain.run();
  EXPECT_NE(input_error([&] {
              tabulated_profile(grain, {0., 5e-6, 20e-6}, {0., 1e-7, 5e-8});
            }).find("monoton"),
            std::string::npos);
  EXPECT_NE(input_error([&] {
              tabulated_profile(grain, {0., 5e-6, 4e-6}, {0., 1e-7, 2e-7});
            }).find("increasing"),
            std::string::npos);
  EXPECT_NE(input_error([&] { tabulated_profile(grain, {0., 5e-6}, {0., 1e-7}); }).find("zone"), std::string::npos);
  // A valid table equal to the sphere gives the sphere.
  std::vector<double> r, z;
  for (int k = 0; k <= 400; ++k) r.push_back(k * 0.05e-6), z.push_back(sphere_cap_height(40e-6, r.back()));
  const auto t = tabulated_profile(grain, r, z), s = sphere_profile(grain, 40e-6);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(t[i], s[i], 1e-3 * s.back());
}
