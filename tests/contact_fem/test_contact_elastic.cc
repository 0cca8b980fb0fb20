// Part 1 validation (fast variant): the axisymmetric FEM contact against Hertz and Digby
// (eqs. 5-6 through common/digby.h) for both contact families.
#include "contact_test_utils.h"

#include <gtest/gtest.h>

using namespace contact_test;

namespace
{
  ElasticLoadResult solve_at_radius(const ContactGeometry &g, const MeshParameters &m, double a)
  {
    const Material q;
    ElasticContact contact(g, q, m, ContactSolverParameters());
    return contact.solve_force(force_for_radius(g, q, a));
  }
}  // namespace

// The grain itself (body = half sphere R): a(N) within 1%, sigma_n within 3%, N(approach)
// within 2% while the finite-sphere term is small (a/R <= 0.05). At a/R = 0.1 the centre
// approach of a finite grain is smaller than the half-space approach of Hertz (N(approach)
// +3.5%, mesh-converged: physics, not discretisation; see docs/contact_fem_validation.md): bounded here.
TEST(ContactElastic, HertzGrainGrain)
{
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.);
  for (const double aR : {0.01, 0.05, 0.1})
    {
      const ElasticLoadResult r = solve_at_radius(g, mesh(), aR * g.grain_radius);
      const Errors e = errors(r);
      print("Hertz grain", aR, r, e);
      EXPECT_LT(std::abs(e.radius), 0.01) << aR;
      EXPECT_LT(e.stress, 0.03) << aR;
      EXPECT_LT(std::abs(e.pressure_integral), 0.01) << aR;
      if (aR <= 0.05) EXPECT_LT(std::abs(e.force_at_approach), 0.02) << aR;
      else EXPECT_TRUE(e.force_at_approach > 0. && e.force_at_approach < 0.05) << aR;
      EXPECT_LT(r.complementarity_residual, 1e-10);
    }
}

// The same solver with an elastic body of radius 50 R (a half-space for the contact, the
// profile still the sphere R): Hertz theory exactly applies, all tolerances of docs/contact_fem_validation.md.
TEST(ContactElastic, HertzHalfSpace)
{
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.);
  for (const double aR : {0.01, 0.03, 0.1})
    {
      const ElasticLoadResult r = solve_at_radius(g, mesh(50., 0.15, 50.), aR * g.grain_radius);
      const Errors e = errors(r);
      print("Hertz half-space", aR, r, e);
      EXPECT_LT(std::abs(e.radius), 0.01) << aR;
      EXPECT_LT(e.stress, 0.03) << aR;
      EXPECT_LT(std::abs(e.force_at_approach), 0.02) << aR;
    }
}

// Grain on a wall: Digby with 2 E_Y/(1-nu^2) and r_ij = 2R; same a, Delta h = d.
TEST(ContactElastic, HertzGrainWall)
{
  const ContactGeometry g = geometry(ContactFamily::grain_wall, 0.);
  const ElasticLoadResult r = solve_at_radius(g, mesh(), 0.02 * g.grain_radius);
  const Errors e = errors(r);
  print("Hertz grain-wall", 0.02, r, e);
  EXPECT_LT(std::abs(e.radius), 0.01);
  EXPECT_LT(std::abs(e.force_at_approach), 0.02);
  EXPECT_LT(e.stress, 0.03);
  EXPECT_NEAR(r.approach, r.grain_approach, 1e-15);
}

// Digby: flat a0/R = 0.05 and 0.1, loads with a = 1.5 a0 and 2 a0.
TEST(ContactElastic, DigbyFlat)
{
  for (const ContactFamily family : {ContactFamily::grain_grain, ContactFamily::grain_wall})
    for (const double a0R : {0.05, 0.1})
      for (const double ratio : {1.5, 2.})
        {
          const ContactGeometry g = geometry(family, a0R * 40e-6);
          for (const double body : {1., 50.})
            {
              const ElasticLoadResult r = solve_at_radius(g, mesh(50., 0.15, body), ratio * g.initial_flat_radius);
              const Errors e = errors(r);
              print(body > 1. ? "Digby half-space" : "Digby grain", ratio * a0R, r, e);
              EXPECT_LT(std::abs(e.radius), 0.02);
              EXPECT_LT(std::abs(e.pressure_integral), 0.01);
              // The grain's centre approach carries the finite-sphere term (as for Hertz):
              // 2.3% at a/R = 0.075, 10% at 0.2 (docs/contact_fem_validation.md).
              if (body > 1.)
                {
                  EXPECT_LT(std::abs(e.force_at_approach), 0.02);
                }
              else if (ratio * a0R <= 0.1)
                {
                  EXPECT_LT(std::abs(e.force_at_approach), 0.05);
                }
            }
        }
}

// Approach control reproduces force control.
TEST(ContactElastic, ApproachControlInvertsForceControl)
{
  const Material q;
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 2e-6);
  ElasticContact contact(g, q, mesh(), ContactSolverParameters());
  const ElasticLoadResult f = contact.solve_force(0.2);
  const ElasticLoadResult d = contact.solve_approach(f.approach);
  // (the two solves build their meshes from slightly different Digby estimates)
  EXPECT_NEAR(d.force, 0.2, 2e-3 * 0.2);
  EXPECT_NEAR(d.contact_radius, f.contact_radius, 2e-3 * f.contact_radius);
}

// The mesh that follows a dissolved surface (MappingQEulerian): a zero dissolved thickness is
// the sphere's compliance, bitwise; the grain truncated by a flat of radius 0.3 R (a removed cap
// of 0.046 R) is stiffer under a pressure on the flat, by less than 10 %; and following zeros
// again gives back the sphere's compliance.
TEST(ContactElastic, DissolvedSurfaceMeshIsTheTruncatedGrain)
{
  const double R = 40e-6, a0 = 0.3 * R;
  const Material q;
  MeshRefinement m = mesh().for_contact_radius(R, 1.25 * a0);
  ElasticGrain grain(R, q.youngs_modulus, q.poisson_ratio, m);
  grain.run();
  const Eigen::MatrixXd sphere = grain.surface_compliance();
  const std::vector<double> &r = grain.node_radii();
  grain.follow_dissolved_surface(std::vector<double>(r.size(), 0.));
  EXPECT_EQ((grain.surface_compliance() - sphere).cwiseAbs().maxCoeff(), 0.);

  std::vector<double> cap(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    cap[i] = std::max(0., sphere_cap_height(R, a0) - sphere_cap_height(R, r[i]));
  grain.follow_dissolved_surface(cap);
  const Eigen::MatrixXd truncated = grain.surface_compliance();
  EXPECT_LT((truncated - truncated.transpose()).cwiseAbs().maxCoeff(), 1e-12 * truncated.cwiseAbs().maxCoeff());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(truncated).info(), Eigen::Success);
  // A uniform pressure on the flat (a point force's diagonal entry is a singular, mesh-bound
  // number; a distributed load's work is not): the truncated grain does less work, by a few
  // per cent at most (the removed layer is 0.046 R of a body loaded over 0.3 R).
  Eigen::VectorXd f = Eigen::VectorXd::Zero(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] < a0) f[i] = grain.node_areas()[i];
  EXPECT_GT((f.array() > 0.).count(), 20);
  const double work_sphere = f.dot(sphere * f), work_truncated = f.dot(truncated * f);
  std::printf("uniform pressure on the flat r < 0.3 R: work of the truncated grain / the sphere's = %.5f\n",
              work_truncated / work_sphere);
  EXPECT_LT(work_truncated, work_sphere);
  EXPECT_GT(work_truncated, 0.9 * work_sphere);
  grain.follow_dissolved_surface(std::vector<double>(r.size(), 0.));
  EXPECT_LT((grain.surface_compliance() - sphere).cwiseAbs().maxCoeff(), 1e-12 * sphere.cwiseAbs().maxCoeff());
}
