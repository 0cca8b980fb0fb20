// The local correction of creep stages (LocalEquilibrium) on a small prepared pack:
//  - one sphere pushed off its equilibrium: Newton on its neighbourhood alone, the rest held,
//    brings it back to the equilibrium it left, and moves no sphere outside the neighbourhood;
//  - a creep stage where one contact dissolves far more than the others: the chord steps with
//    the reference factorisation stall, local corrections finish the stage without a full
//    factorisation, at the equilibrium a fresh Newton solve finds.
#include "../../aggregate_dem/equilibrium.h"
#include "../../aggregate_dem/local_equilibrium.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  constexpr double p_c = 60e6;

  /// The prepared pack at equilibrium under p_c, its new contacts remembered.
  struct LoadedPack
  {
    pscreep_test::PreparedTestPack prepared{150, 11};
    SpherePack pack = prepared.pack;
    ContactMemoryMap memory = prepared.memory;
    LoadedPack()
    {
      QuasiStaticEquilibrium(prepared.law, EquilibriumParameters()).solve_stress_controlled(pack, memory, p_c);
      remember_new_contacts(pack, memory, prepared.law);
    }
  };

  const LoadedPack &loaded()
  {
    static const LoadedPack p;
    return p;
  }

  double max_distance(const SpherePack &a, const SpherePack &b)
  {
    double d = 0.;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a.position[i] - b.position[i]).norm());
    return d;
  }

  /// The sphere with the most contacts (a well-held one: its equilibrium is isolated).
  unsigned int best_held_sphere(const PackEnergy &energy, unsigned int n)
  {
    std::vector<unsigned int> count(n, 0);
    for (std::size_t k = 0; k < energy.candidates().size(); ++k)
      if (energy.evaluations()[k].force > 0.)
        {
          ++count[energy.candidates()[k].i];
          if (!energy.candidates()[k].wall) ++count[energy.candidates()[k].j];
        }
    return std::max_element(count.begin(), count.end()) - count.begin();
  }
}  // namespace

TEST(LocalEquilibrium, PushedSphereReturnsToItsEquilibrium)
{
  const LoadedPack &L = loaded();
  PackEnergy energy(L.prepared.law, 0.1);
  energy.rebuild(L.pack, L.memory);
  energy.evaluate(L.pack, false);
  const unsigned int s = best_held_sphere(energy, L.pack.size());

  // Pushed by 0.5 % of its radius (about twice the largest overlaps of the pack's contacts).
  SpherePack pushed = L.pack;
  pushed.position[s] += 5e-3 * L.pack.radius[s] * Eigen::Vector3d(1., -0.5, 0.3).normalized();
  energy.evaluate(pushed, false);
  Eigen::VectorXd g;
  energy.gradient(pushed, true, p_c, g);
  const double pushed_force = g.segment<3>(3 * s).norm();
  ASSERT_GT(pushed_force, 1e-2);  // N: far from the tolerance

  LocalEquilibrium local({});
  const LocalEquilibrium::Result r = local.solve(energy, pushed, L.memory, g, 1e-7, 0.25 * pushed.min_radius());
  std::cout << "local: " << r.spheres << " spheres, " << r.iterations << " Newton iterations, largest force "
            << r.largest_force << " N (pushed: " << pushed_force << " N)\n";
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.largest_force, 1e-7);
  EXPECT_LT(r.spheres, pushed.size());  // a neighbourhood, not the pack
  EXPECT_TRUE(std::binary_search(local.spheres().begin(), local.spheres().end(), s));
  // Spheres outside the neighbourhood did not move at all.
  for (unsigned int i = 0; i < pushed.size(); ++i)
    if (!std::binary_search(local.spheres().begin(), local.spheres().end(), i))
      {
        EXPECT_EQ(pushed.position[i], L.pack.position[i]) << i;
      }
  // Back at the equilibrium it left (to 1e-6 N, 1e-7 N over contact stiffnesses ~1e5-1e6 N/m:
  // ~1e-12 m; the push was 2e-7 m).
  EXPECT_LT(max_distance(pushed, L.pack), 1e-10);
  // The evaluations handed back are those of the corrected pack.
  Eigen::VectorXd g_after, g_fresh;
  energy.gradient(pushed, true, p_c, g_after);
  PackEnergy fresh(L.prepared.law, 0.1);
  fresh.rebuild(pushed, L.memory);
  fresh.evaluate(pushed, false);
  fresh.gradient(pushed, true, p_c, g_fresh);
  EXPECT_LT((g_after - g_fresh).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LocalEquilibrium, CreepStageWithOneStrongContactChangeNeedsNoFullFactorisation)
{
  const LoadedPack &L = loaded();
  ContactMemoryMap memory = L.memory;
  QuasiStaticEquilibrium eq(L.prepared.law, EquilibriumParameters());
  eq.set_reference_state(L.pack, memory, p_c);

  // A small dissolution on every contact, as in one creep stage, and on one loaded
  // grain-grain contact of a well-held sphere 1.5 times its approach: it opens, and the chord
  // steps with the reference factorisation (where it is still closed) meet a local event.
  PackEnergy energy(L.prepared.law, 0.1);
  energy.rebuild(L.pack, memory);
  energy.evaluate(L.pack, false);
  const unsigned int s = best_held_sphere(energy, L.pack.size());
  double approach = 0.;
  unsigned int partner = 0;
  for (std::size_t c = 0; c < energy.candidates().size(); ++c)
    {
      const PackEnergy::Candidate &cand = energy.candidates()[c];
      const double a = cand.memory.h0 - energy.evaluations()[c].distance;
      if (!cand.wall && (cand.i == s || cand.j == s) && a > approach)
        {
          approach = a;
          partner = cand.i == s ? cand.j : cand.i;
        }
    }
  ASSERT_GT(approach, 0.);
  std::vector<double> du = memory.dissolved();
  std::size_t k = 0, strong = du.size();
  for (const auto &e : memory.entries())
    {
      du[k] += 2e-10;
      if (e.first == ContactMemoryMap::key(std::min(s, partner), std::max(s, partner))) strong = k;
      ++k;
    }
  ASSERT_LT(strong, du.size());
  du[strong] += 1.5 * approach;
  memory.set_dissolved(L.pack, du);

  SpherePack stage;
  const EquilibriumReport rs = eq.solve_from_reference(stage, memory);
  std::cout << "chord + local: " << rs.describe() << "\n";
  EXPECT_LE(rs.max_unbalanced_force, 1e-6);
  EXPECT_LE(rs.box_force_residual, 1e-6);
  EXPECT_EQ(rs.factorizations, 0u);  // no full factorisation
  EXPECT_GT(rs.local_factorizations, 0u);
  EXPECT_EQ(eq.counters().local_solves, 1u);
  EXPECT_EQ(eq.counters().newton_fallbacks, 0u);

  // Without local corrections the same stage needs Newton on the whole pack ...
  EquilibriumParameters no_local;
  no_local.local_corrections = 0;
  QuasiStaticEquilibrium plain(L.prepared.law, no_local);
  plain.set_reference_state(L.pack, memory, p_c);
  memory.set_dissolved(L.pack, du);
  SpherePack newton;
  const EquilibriumReport rn = plain.solve_from_reference(newton, memory);
  std::cout << "chord + Newton: " << rn.describe() << "\n";
  EXPECT_GT(rn.factorizations, 0u);
  // ... and finds the same equilibrium: both to 1e-6 N, so ~1e-11 m apart for the spheres (as
  // in the tests of the linear solvers); for the box, the residuals of the ~40 upper-wall
  // spheres (each up to 1e-6 N) over the wall stiffness (~2e7 N/m) allow ~2e-12 m (measured:
  // 8e-14 m).
  EXPECT_LT(max_distance(stage, newton), 1e-9);
  EXPECT_NEAR(stage.box[0], newton.box[0], 1e-9 * newton.box[0]);
}
