// The local correction of creep stages (LocalEquilibrium) on a small prepared pack:
//  - one sphere pushed off its equilibrium: Newton on its neighbourhood alone, the rest held,
//    brings it back to the equilibrium it left, and moves no sphere outside the neighbourhood;
//  - a creep stage where one contact dissolves far more than the others: the chord steps with
//    the reference factorisation stall, local corrections finish the stage without a full
//    factorisation, at the equilibrium a fresh Newton solve finds.
#include "../../aggregate_dem/equilibrium.h"
#include "../../aggregate_dem/anderson_acceleration.h"
#include "../../aggregate_dem/local_equilibrium.h"
#include "prepared_test_pack.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

using namespace pscreep;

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
      QuasiStaticEquilibrium(prepared.law, EquilibriumSettings()).solve_stress_controlled(pack, memory, p_c);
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
  const LocalEquilibrium::Result r =
    local.solve(energy, pushed, L.memory, g, 1e-7, 0.25 * pushed.min_radius());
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
  QuasiStaticEquilibrium eq(L.prepared.law, EquilibriumSettings());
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
  EquilibriumSettings no_local;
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
  EXPECT_NEAR(stage.box_side, newton.box_side, 1e-9 * newton.box_side);
}

// 'Reference steps': the factorisation of an earlier accepted state serves the stages of the
// next ones (chord steps with an older H0 converge to the same equilibrium, without a full
// factorisation) until it has served that many steps; then the accepted state is refactorised.
TEST(LocalEquilibrium, KeptReferenceFactorisationServesLaterStates)
{
  const LoadedPack &L = loaded();
  EquilibriumSettings kept;
  kept.reference_steps = 3;
  QuasiStaticEquilibrium eq(L.prepared.law, kept);
  ContactMemoryMap memory = L.memory;
  std::vector<double> du = memory.dissolved();
  eq.set_reference_state(L.pack, memory, p_c);
  const unsigned long first = eq.counters().factorizations;
  ASSERT_GT(first, 0u);

  // Two accepted steps of a uniform dissolution (as a creep step: 2e-10 m on every contact).
  SpherePack accepted = L.pack;
  for (int step = 1; step <= 2; ++step)
    {
      for (double &x : du) x += 2e-10;
      memory.set_dissolved(L.pack, du);
      SpherePack stage;
      const EquilibriumReport r = eq.solve_from_reference(stage, memory);
      EXPECT_LE(r.max_unbalanced_force, 1e-6);
      EXPECT_LE(r.box_force_residual, 1e-6);
      EXPECT_EQ(r.factorizations, 0u) << step;
      accepted = stage;
      eq.set_reference_state(accepted, memory, p_c);
      ASSERT_NE(eq.factorized_state(), nullptr);
      EXPECT_EQ(eq.counters().factorizations, first) << step;  // kept
      EXPECT_EQ(eq.factorized_state()->steps, 1u + step);
      EXPECT_EQ(eq.factorized_state()->pack.position, L.pack.position);  // the first state's
    }

  // A stage from the third accepted state with the first state's factorisation finds the
  // equilibrium a freshly factorised reference finds (both to 1e-6 N: ~1e-11 m apart, see above).
  for (double &x : du) x += 2e-10;
  memory.set_dissolved(L.pack, du);
  SpherePack with_kept, with_fresh;
  const EquilibriumReport rk = eq.solve_from_reference(with_kept, memory);
  EXPECT_EQ(rk.factorizations, 0u);
  QuasiStaticEquilibrium fresh(L.prepared.law, EquilibriumSettings());
  fresh.set_reference_state(accepted, memory, p_c);
  fresh.solve_from_reference(with_fresh, memory);
  EXPECT_LT(max_distance(with_kept, with_fresh), 1e-9);
  EXPECT_NEAR(with_kept.box_side, with_fresh.box_side, 1e-9 * with_fresh.box_side);

  // It has served 3 steps: the next accepted state is factorised.
  eq.set_reference_state(with_kept, memory, p_c);
  EXPECT_GT(eq.counters().factorizations, first);
  EXPECT_EQ(eq.factorized_state()->steps, 1u);
  EXPECT_EQ(eq.factorized_state()->pack.position, with_kept.position);
}

// Anderson acceleration of a linear fixed-point iteration x <- x + M^-1 (b - A x) whose
// "preconditioner" M is A with three directions wrong by a factor of 10-100 (as H0 where
// contacts changed): the plain iteration contracts by only 0.9-0.99 per step along them, the
// accelerated one (memory 5 >= the number of bad directions) reaches 1e-10 in a few steps more
// than there are bad directions.
TEST(AndersonAcceleration, RemovesTheFewSlowDirectionsOfAChordIteration)
{
  const int n = 40;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
  {
    Eigen::MatrixXd R(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) R(i, j) = std::sin(1. + i * 7. + j * 3.);  // fixed, full rank
    Q = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ();
  }
  Eigen::VectorXd lambda(n), mu(n);
  for (int i = 0; i < n; ++i) lambda[i] = 1. + i;  // A's spectrum
  mu = lambda;
  mu[3] *= 10.;  // M too stiff there: step 1/10 of what is needed
  mu[17] *= 30.;
  mu[31] *= 100.;
  const Eigen::MatrixXd A = Q * lambda.asDiagonal() * Q.transpose();
  const Eigen::MatrixXd M_inv = Q * mu.cwiseInverse().asDiagonal() * Q.transpose();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n), solution = A.ldlt().solve(b);

  auto iterations = [&](unsigned int memory) {
    AndersonAcceleration anderson(memory);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), step;
    for (int k = 1; k <= 2000; ++k)
      {
        anderson.step(x, M_inv * (b - A * x), step);
        x += step;
        if ((x - solution).norm() <= 1e-10 * solution.norm()) return k;
      }
    return 2001;
  };
  const int plain = iterations(0), accelerated = iterations(5);
  std::cout << "chord iterations to 1e-10: plain " << plain << ", Anderson(5) " << accelerated << "\n";
  EXPECT_GT(plain, 1000);  // 0.99^k = 1e-10: k ~ 2300
  EXPECT_LE(accelerated, 12);
}
