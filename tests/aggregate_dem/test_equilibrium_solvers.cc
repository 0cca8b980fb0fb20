// The equilibrium solver's interchangeable parts on a prepared random pack:
//  - every linear solver (cholmod, ldlt, pcg) reaches the same equilibrium;
//  - 1 and 2 threads give bitwise the same preparation (FIRE and Newton), also for a pack
//    large enough for CHOLMOD;
//  - progress lines from inside a solve leave its result bitwise unchanged;
//  - the creep predictor (reference factorisation + chord steps) reaches the equilibrium a
//    fresh Newton solve finds, without refactorising for a small dissolution increment.
#include "../../aggregate_dem/compaction.h"
#include "../../aggregate_dem/pack_energy.h"
#include "../../aggregate_dem/parallel.h"
#include "../../aggregate_dem/preparation.h"
#include "../../common/blas_threads.h"
#include "../../common/material.h"

#include <deal.II/base/multithread_info.h>

#include <gtest/gtest.h>

#include <omp.h>
#include <tbb/global_control.h>

#include <cstring>
#include <fstream>
#include <string>

#include <dlfcn.h>

using namespace pscreep;
using namespace pscreep::aggregate_dem;

namespace
{
  ContactLaw quartz_law(double new_a0)
  {
    const Material q;
    return {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), new_a0};
  }

  struct Prepared
  {
    SpherePack pack;
    ContactMemoryMap memory;
    PreparationResult result;
    explicit Prepared(unsigned int n)
    {
      PackParameters s;
      s.n_spheres = n;
      s.seed = 11;
      pack = generate_random_pack(s);
      PreparationParameters ps;
      ps.cycles = 1;
      PackPreparation prep(ps, quartz_law(0.), EquilibriumParameters());
      result = prep.run(pack, memory);
    }
  };

  const Prepared &pack150()
  {
    static const Prepared p(150);
    return p;
  }

  double max_distance(const SpherePack &a, const SpherePack &b)
  {
    double d = 0.;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a.position[i] - b.position[i]).norm());
    return d;
  }
}  // namespace

TEST(EquilibriumSolvers, AllLinearSolversReachTheSameEquilibrium)
{
  const Prepared &P = pack150();
  // From the equilibrium at 60 MPa, each solver finds the one at 63 MPa: close enough that the
  // Hessian is positive definite along the way, so the paths differ only by the linear solves.
  // (From far away, where it is indefinite, the shifts and so the paths may differ, and a
  // frictionless pack has many equilibria.)
  SpherePack start = P.pack;
  QuasiStaticEquilibrium(quartz_law(0.2e-6), EquilibriumParameters()).solve_stress_controlled(start, P.memory, 60e6);
  SpherePack reference;
  for (const std::string method : {"cholmod", "ldlt", "pcg"})
    {
      EquilibriumParameters s;
      s.linear_solver.method = method;
      s.relaxation = false;  // the same Newton path for every solver: only the linear solve differs
      QuasiStaticEquilibrium eq(quartz_law(0.2e-6), s);
      SpherePack pack = start;
      const EquilibriumReport rep = eq.solve_stress_controlled(pack, P.memory, 63e6);
      std::cout << method << ": " << rep.describe() << "\n";
      EXPECT_EQ(eq.linear_solver_name(PackEnergy::n_dofs(pack, true)), method);
      EXPECT_LE(rep.max_unbalanced_force, s.force_tolerance);
      EXPECT_LE(rep.box_force_residual, s.force_tolerance);
      EXPECT_LT(rep.pressure_error, 1e-6);
      if (reference.size() == 0)
        {
          reference = pack;
          continue;
        }
      // Both are equilibria to 1e-6 N; contact stiffnesses E* a ~ 1e5-1e6 N/m put the
      // difference of positions at ~1e-11 m; 1e-9 m (2.5e-5 radii) would catch a wrong solve.
      EXPECT_LT(max_distance(pack, reference), 1e-9) << method;
      // The box: 1e-6 N over the stiffness of the ~40 upper-wall contacts (~2e7 N/m) is ~5e-14 m.
      EXPECT_NEAR(pack.box[0], reference.box[0], 1e-10 * reference.box[0]) << method;
    }
}

TEST(EquilibriumSolvers, ProgressLinesLeaveTheEquilibriumBitwiseUnchanged)
{
  // FIRE from the prepared state to 80 MPa, then Newton: once with a line after every
  // iteration, once without any. The lines must name the methods and leave the path alone.
  const Prepared &P = pack150();
  SpherePack packs[2] = {P.pack, P.pack};
  EquilibriumReport reports[2];
  std::string printed[2];
  for (int verbose : {0, 1})
    {
      EquilibriumParameters s;
      s.progress_interval = verbose ? 1e-12 : 0.;
      QuasiStaticEquilibrium eq(quartz_law(0.2e-6), s);
      testing::internal::CaptureStderr();
      reports[verbose] = eq.solve_stress_controlled(packs[verbose], P.memory, 80e6);
      printed[verbose] = testing::internal::GetCapturedStderr();
    }
  EXPECT_EQ(printed[0], "");
  EXPECT_GT(reports[1].relaxation_iterations, 0u);
  EXPECT_NE(printed[1].find("equilibrium of 150 spheres: FIRE iteration 1 "), std::string::npos);
  EXPECT_NE(printed[1].find("Newton iteration 0 "), std::string::npos);
  EXPECT_EQ(reports[0].relaxation_iterations, reports[1].relaxation_iterations);
  EXPECT_EQ(reports[0].iterations, reports[1].iterations);
  EXPECT_EQ(packs[0].box[0], packs[1].box[0]);
  EXPECT_EQ(0,
            std::memcmp(packs[0].position.data(), packs[1].position.data(), packs[0].size() * sizeof(Eigen::Vector3d)));
}

TEST(EquilibriumSolvers, OneAndTwoThreadsAreBitwiseIdentical)
{
  SpherePack packs[2];
  unsigned long fire[2];
  for (unsigned int t : {1u, 2u})
    {
      set_thread_count(t);
      PackParameters s;
      s.n_spheres = 400;  // > 2 x 256 candidates per chunk: the loops really split
      s.seed = 5;
      SpherePack pack = generate_random_pack(s);
      ContactMemoryMap memory;
      PreparationParameters ps;
      ps.cycles = 1;
      ps.pressure_increments = 2;
      PackPreparation prep(ps, quartz_law(0.), EquilibriumParameters());
      fire[t - 1] = prep.run(pack, memory).relaxation_iterations;
      packs[t - 1] = pack;
    }
  set_thread_count(0);
  EXPECT_EQ(fire[0], fire[1]);
  EXPECT_GT(fire[0], 0u);
  EXPECT_EQ(packs[0].box[0], packs[1].box[0]);
  EXPECT_EQ(0,
            std::memcmp(packs[0].position.data(), packs[1].position.data(), packs[0].size() * sizeof(Eigen::Vector3d)));
}

TEST(EquilibriumSolvers, OneAndTwoThreadsAreBitwiseIdenticalWithCholmod)
{
  // 1000 spheres: 3000 unknowns, at the ldlt/cholmod switch, so Newton factorises with
  // CHOLMOD, and every sphere loop has 4 chunks. A short jamming (few FIRE iterations per
  // increment: any dense state will do), an affine strain of 1 %, and the equilibrium in that
  // box: Newton first (four CHOLMOD factorisations whatever happens), then FIRE and Newton.
  SpherePack packs[2];
  EquilibriumReport reports[2];
  for (unsigned int t : {1u, 2u})
    {
      set_thread_count(t);
      PackParameters s;
      s.n_spheres = 1000;
      s.seed = 5;
      SpherePack pack = generate_random_pack(s);
      EquilibriumParameters es;
      es.newton_budget = 4;
      PreparationParameters ps;
      ps.jamming_iterations = 300;
      PreparationResult jammed;
      PackPreparation(ps, quartz_law(0.), es).jam(pack, jammed);
      pack.box *= 0.99;
      for (Eigen::Vector3d &x : pack.position) x *= 0.99;
      QuasiStaticEquilibrium eq(quartz_law(0.), es);
      EXPECT_EQ(eq.linear_solver_name(PackEnergy::n_dofs(pack, false)), "cholmod");
      reports[t - 1] = eq.solve_strain_controlled(pack, ContactMemoryMap(pack.size()));
      packs[t - 1] = pack;
    }
  set_thread_count(0);
  std::cout << "1 thread:  " << reports[0].describe() << "\n2 threads: " << reports[1].describe() << "\n";
  EXPECT_GT(reports[0].iterations, 0u);  // Newton ran: the factorisations are in the comparison
  EXPECT_GT(reports[0].relaxation_iterations, 0u);
  EXPECT_EQ(reports[0].iterations, reports[1].iterations);
  EXPECT_EQ(reports[0].relaxation_iterations, reports[1].relaxation_iterations);
  EXPECT_EQ(packs[0].box[0], packs[1].box[0]);
  EXPECT_EQ(0,
            std::memcmp(packs[0].position.data(), packs[1].position.data(), packs[0].size() * sizeof(Eigen::Vector3d)));
}

TEST(EquilibriumSolvers, CreepPredictorReachesTheNewtonEquilibrium)
{
  const Prepared &P = pack150();
  const double p_c = 60e6;
  QuasiStaticEquilibrium eq(quartz_law(0.2e-6), EquilibriumParameters());
  SpherePack loaded = P.pack;
  ContactMemoryMap memory = P.memory;
  eq.solve_stress_controlled(loaded, memory, p_c);
  remember_new_contacts(loaded, memory, quartz_law(0.2e-6));
  eq.set_reference_state(loaded, memory, p_c);

  // A small dissolution increment on every contact, as in one creep stage.
  std::vector<double> du = memory.dissolved();
  for (std::size_t k = 0; k < du.size(); ++k) du[k] = 2e-10 * (1. + 0.5 * std::sin(double(k)));
  memory.set_dissolved(loaded, du);

  SpherePack predicted;
  const EquilibriumReport rp = eq.solve_from_reference(predicted, memory);
  std::cout << "predictor: " << rp.describe() << "\n";
  EXPECT_LE(rp.max_unbalanced_force, 1e-6);
  EXPECT_LE(rp.box_force_residual, 1e-6);
  EXPECT_EQ(rp.factorizations, 0u);  // the chord steps converged with the reference factorisation
  EXPECT_GE(rp.iterations, 1u);

  QuasiStaticEquilibrium fresh(quartz_law(0.2e-6), EquilibriumParameters());
  SpherePack newton = loaded;
  const EquilibriumReport rn = fresh.solve_stress_controlled(newton, memory, p_c);
  std::cout << "Newton:    " << rn.describe() << "\n";
  EXPECT_LT(max_distance(predicted, newton), 1e-9);
  // Both are equilibria to 1e-6 N: the box residual alone allows ~5e-14 m (as above), and the
  // sphere residuals on the ~40 upper-wall spheres (each up to 1e-6 N, the predictor stops
  // at 5e-7 N) up to ~40 x 1e-6 N / 2e7 N/m = 2e-12 m; measured 9e-14 m.
  EXPECT_NEAR(predicted.box[0], newton.box[0], 1e-9 * newton.box[0]);  // 4e-13 m
  EXPECT_LT(predicted.box[0], loaded.box[0]);                          // dissolution compacts
}

TEST(EquilibriumSolvers, AdoptedNeighbourListEvaluatesAsARebuiltOne)
{
  // A creep stage takes the reference's list instead of searching again: same candidates,
  // memories refreshed, so the same energy and gradient (bitwise) as a rebuild.
  const Prepared &P = pack150();
  const ContactLaw law = quartz_law(0.2e-6);
  ContactMemoryMap memory = P.memory;
  PackEnergy reference(law, 0.1), rebuilt(law, 0.1), adopted(law, 0.1);
  reference.rebuild(P.pack, memory);
  std::vector<double> du = memory.dissolved();
  for (std::size_t k = 0; k < du.size(); ++k) du[k] = 3e-9 * (1. + std::cos(double(k)));
  memory.set_dissolved(P.pack, du);
  rebuilt.rebuild(P.pack, memory);
  adopted.adopt_list(reference, memory, P.pack);
  ASSERT_EQ(adopted.candidates().size(), rebuilt.candidates().size());
  rebuilt.evaluate(P.pack, true);
  adopted.evaluate(P.pack, true);
  Eigen::VectorXd g_rebuilt, g_adopted;
  rebuilt.gradient(P.pack, true, 60e6, g_rebuilt);
  adopted.gradient(P.pack, true, 60e6, g_adopted);
  EXPECT_EQ(adopted.energy(P.pack, true, 60e6), rebuilt.energy(P.pack, true, 60e6));
  EXPECT_EQ((g_adopted - g_rebuilt).cwiseAbs().maxCoeff(), 0.);
  EXPECT_GT(g_rebuilt.norm(), 0.);  // the dissolution unbalanced the pack: a real comparison
}

TEST(EquilibriumSolvers, IncipientContactsStiffenTheReferenceHessian)
{
  // One sphere (r = 40 um) touching the lower x wall at zero force, in a box far larger than
  // it: without the incipient term its x stiffness is only the 1e-9 regularisation; with it,
  // the first-touch stiffness of a flat contact, dN/dDelta h = E* a0 (Digby's a -> a0).
  const Material q;
  const double a0 = 0.2e-6, r = 40e-6;
  const ContactLaw law = quartz_law(a0);
  SpherePack pack;
  pack.box.setConstant(1e-3);
  pack.radius = {r};
  ContactMemoryMap memory(1);
  const ContactMemory m = memory.new_contact(pack, 0, 1, law);  // j = n + 0: the lower x wall
  pack.position = {Eigen::Vector3d(m.h0, 0.5e-3, 0.5e-3)};      // centre at h0 from the wall: zero approach
  PackEnergy energy(law, 0.1);
  energy.rebuild(pack, memory);
  energy.evaluate(pack, false);
  const double bare = energy.hessian(pack, false, 0., true).coeff(0, 0);
  const double stiffened = energy.hessian(pack, false, 0., true, 1e-4 * r).coeff(0, 0);
  EXPECT_LT(bare, 1e-20);
  EXPECT_NEAR(stiffened, q.contact_modulus_grain_wall() * a0, 1e-6 * stiffened);
}

TEST(EquilibriumSolvers, ThreadCountRaisesTheProcessLimit)
{
  // pscreep's main holds TBB at one thread; TBB obeys the smallest of all limits, so
  // 'Equilibrium/Threads' must replace that limit, not add one (it once did: 2 threads ran as 1).
  dealii::MultithreadInfo::set_thread_limit(1);
  set_thread_count(2);
  EXPECT_EQ(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism), 2u);
  EXPECT_EQ(thread_count(), 2u);
  set_thread_count(0);
}

TEST(EquilibriumSolvers, CholmodHoldsOpenBlasAtOneThread)
{
  // CHOLMOD's OpenMP loops ask for a fixed 4 threads; no active level keeps them on one.
  {
    LinearSolverParameters s;
    s.method = "cholmod";
    create_linear_solver(s, 3000);
    EXPECT_EQ(omp_get_max_active_levels(), 0);
  }
  // OpenBLAS's pthreads ignore OpenMP: left alone they made cholmod-sized results depend on
  // the machine's core count. The CHOLMOD solver holds them at one thread.
  using GetThreads = int (*)();
  const auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!get) GTEST_SKIP() << "the BLAS in this process is not OpenBLAS";
  LinearSolverParameters s;
  s.method = "cholmod";
  const auto solver = create_linear_solver(s, 3000);
  EXPECT_EQ(solver->name(), "cholmod");
  EXPECT_EQ(get(), 1);
}

namespace
{
  unsigned int threads_of_this_process()
  {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("Threads:", 0) == 0) return std::stoul(line.substr(8));
    return 0;
  }
}  // namespace

TEST(EquilibriumSolvers, HoldingBlasAtOneThreadStopsItsWorkers)
{
  // OpenBLAS starts a worker per further core when it loads; left running, each spun for 0.1 s
  // of CPU in every pscreep process (0.7 s in a contact FEM run). Start a pool of two, then hold.
  using SetThreads = void (*)(int);
  using GetThreads = int (*)();
  using Dgemm =
    void (*)(const char *, const char *, const int *, const int *, const int *, const double *, const double *,
             const int *, const double *, const int *, const double *, double *, const int *);
  const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  const auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  const auto dgemm = reinterpret_cast<Dgemm>(dlsym(RTLD_DEFAULT, "dgemm_"));
  if (!set || !get || !dgemm) GTEST_SKIP() << "the BLAS in this process is not OpenBLAS";
  const int n = 300;  // large enough for OpenBLAS to use its threads
  std::vector<double> a(n * n), b(n * n), c(n * n);
  for (int i = 0; i < n * n; ++i)
    {
      a[i] = (i % 7) * 0.1;
      b[i] = (i % 5) * 0.3;
    }
  const double one = 1., zero = 0.;
  const auto product = [&] {
    dgemm("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);
    return c;
  };
  set(1);
  const std::vector<double> with_one = product();
  set(2);
  product();  // the pool runs (two threads round differently from one)
  const unsigned int before = threads_of_this_process();
  hold_blas_at_one_thread();
  EXPECT_EQ(get(), 1);
  // The pool had at least one worker (two threads just ran); it has as many as the machine has
  // further cores if OpenBLAS started it at load.
  const unsigned int after = threads_of_this_process();
  EXPECT_LT(after, before) << "the idle OpenBLAS workers still run";
  EXPECT_EQ(product(), with_one);  // BLAS still works, in the caller's thread
  hold_blas_at_one_thread();       // harmless twice
  EXPECT_EQ(get(), 1);
  EXPECT_EQ(threads_of_this_process(), after);
}
