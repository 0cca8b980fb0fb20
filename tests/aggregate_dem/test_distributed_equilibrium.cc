// The pack spread over MPI ranks (aggregate_dem/distributed) against the serial path, run with
// two ranks: at the same positions the distributed energy, gradient and wall forces are the
// serial ones; FIRE's path on 2 ranks is the 1-rank one, and the equilibria agree to the force
// tolerance and their dry-compaction statistics to 1e-8 relative, on a prepared 250-sphere pack
// and on its 2 x 2 x 2 mirror tiling (2000 spheres) loaded to 40 MPa; a small strain that does
// not rearrange gives the serial solver's equilibrium as well.
// Progress lines come from the first rank only and leave the solve unchanged. A periodic cell
// (pairs through the faces, ghosts through the x faces) is the serial one at the same
// positions and its equilibrium bitwise the one-rank one.
#include "prepared_test_pack.h"

#include "../../aggregate_dem/distributed/distributed_equilibrium.h"
#include "../../aggregate_dem/mirror_tiling.h"
#include "../../aggregate_dem/pack_statistics.h"
#include "../../common/material.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace pscreep;
  using namespace pscreep::aggregate_dem;

  const pscreep_test::PreparedTestPack &prepared()
  {
    static const pscreep_test::PreparedTestPack p(250, 3);
    return p;
  }

  /// The 2 x 2 x 2 mirror tiling of prepared(): 2000 spheres, the memories copied.
  struct Tiled
  {
    SpherePack pack;
    ContactMemoryMap memory;
  };
  const Tiled &tiled()
  {
    static const Tiled t = [] {
      Tiled tiling;
      mirror_tiling(prepared().pack, prepared().memory, 2, tiling.pack, tiling.memory);
      return tiling;
    }();
    return t;
  }

  EquilibriumParameters tight_settings()
  {
    EquilibriumParameters s;
    s.force_tolerance = 1e-9;  // N: tight, so that the statistics can be compared to 1e-8
    return s;
  }

  double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

  /// The statistics a dry compaction reports, of two equilibria of the same pack.
  void expect_same_statistics(const SpherePack &a, const SpherePack &b, const ContactMemoryMap &memory,
                              const ContactLaw &law, double tolerance)
  {
    const PackStatistics sa = pack_statistics(a, memory, find_contacts(a, memory, law));
    const PackStatistics sb = pack_statistics(b, memory, find_contacts(b, memory, law));
    EXPECT_LT(relative(sa.porosity, sb.porosity), tolerance);
    EXPECT_LT(relative(sa.box[0], sb.box[0]), tolerance);
    EXPECT_EQ(sa.n_contacts, sb.n_contacts);
    EXPECT_LT(relative(sa.coordination_without_rattlers, sb.coordination_without_rattlers), tolerance);
    EXPECT_LT(relative(sa.N_all.mean, sb.N_all.mean), tolerance);
    EXPECT_LT(relative(sa.pressure, sb.pressure), tolerance);
    // Rattlers carry no load: any position of theirs is an equilibrium. A periodic cell has no
    // fixed origin: a rigid translation of it is the same equilibrium, so it is taken out.
    const std::vector<bool> rattler = find_rattlers(a.size(), find_contacts(a, memory, law));
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    unsigned int loaded = 0;
    for (std::size_t i = 0; i < a.size() && a.periodic(); ++i)
      if (!rattler[i]) shift += a.position[i] - b.position[i], ++loaded;
    if (loaded > 0) shift /= loaded;
    double largest = 0.;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!rattler[i]) largest = std::max(largest, (a.position[i] - b.position[i] - shift).norm());
    EXPECT_LT(largest, 1e-7 * a.mean_radius());
  }

  /// The same bits: every position and the box side (Newton's gathered solve and FIRE do not
  /// depend on the number of ranks).
  void expect_bitwise_equal(const SpherePack &a, const SpherePack &b)
  {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.box[0], b.box[0]);
    unsigned int differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differ += a.position[i] != b.position[i];
    EXPECT_EQ(differ, 0u) << "spheres whose positions differ";
  }
}  // namespace

TEST(DistributedPack, EnergyGradientAndWallForcesAreTheSerialOnes)
{
  const auto &p = prepared();
  SpherePack pack = p.pack;
  pack.strain_affinely(1. - 2e-3);  // forces in every contact
  PackEnergy serial(p.law, 0.1);
  serial.rebuild(pack, p.memory);
  serial.evaluate(pack, true);
  Eigen::VectorXd g_serial;
  serial.gradient(pack, true, 1e7, g_serial);

  DistributedPack slab(MPI_COMM_WORLD, pack, p.memory, 0.1 * pack.mean_radius());
  DistributedEnergy energy(slab, p.law, 0.1);
  ASSERT_EQ(slab.n_ranks(), 2u) << "run with mpirun -np 2";
  EXPECT_GT(slab.n_ghosts(), 0u);
  energy.update();
  energy.evaluate(true);
  Eigen::VectorXd g;
  energy.gradient(true, 1e7, g);

  const double scale = g_serial.head(3 * pack.size()).cwiseAbs().maxCoeff();
  EXPECT_LT(relative(energy.energy(true, 1e7), serial.energy(pack, true, 1e7)), 1e-12);
  EXPECT_LT(std::abs(g[g.size() - 1] - g_serial[3 * pack.size()]), 1e-9 * std::abs(g_serial[3 * pack.size()]) + 1e-12);
  // The owned spheres' rows: compared through the whole pack gathered on every rank.
  SpherePack gathered = pack;
  slab.gather(gathered);
  double gradient_error = 0.;
  std::vector<double> mine(3 * pack.size(), 0.);
  for (unsigned int i = 0; i < slab.n_owned(); ++i)
    {
      // Find sphere i of the slab in the pack by position (positions are unchanged here).
      unsigned int k = 0;
      while ((pack.position[k] - slab.local().position[i]).norm() > 0.) ++k;
      gradient_error = std::max(gradient_error, (g.segment<3>(3 * i) - g_serial.segment<3>(3 * k)).norm());
    }
  EXPECT_LT(slab.max(gradient_error), 1e-12 * scale);
  const auto f = energy.wall_forces(), f_serial = serial.wall_forces();
  for (unsigned int w = 0; w < n_walls; ++w) EXPECT_LT(relative(f[w], f_serial[w]), 1e-12) << "wall " << w;
  for (std::size_t i = 0; i < pack.size(); ++i) EXPECT_EQ(gathered.position[i], pack.position[i]);
}

namespace
{
  /// The stress-controlled equilibrium of `start` at p_c on one rank and on all ranks.
  void expect_stress_controlled_agreement(const SpherePack &start, const ContactMemoryMap &memory,
                                          const ContactLaw &law, double p_c)
  {
    SpherePack one = start, two = start;
    const EquilibriumReport r1 =
      DistributedEquilibrium(MPI_COMM_SELF, law, tight_settings()).solve_stress_controlled(one, memory, p_c);
    const EquilibriumReport r2 =
      DistributedEquilibrium(MPI_COMM_WORLD, law, tight_settings()).solve_stress_controlled(two, memory, p_c);
    for (const EquilibriumReport *r : {&r1, &r2})
      {
        EXPECT_LE(r->max_unbalanced_force, 1e-9);
        EXPECT_LE(r->box_force_residual, 1e-9);
        EXPECT_LT(r->pressure_error, 1e-6);
      }
    // FIRE's path and Newton's gathered solves are bitwise the same on any number of ranks.
    EXPECT_EQ(r1.relaxation_iterations, r2.relaxation_iterations);
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_GT(r2.iterations, 0u);
    expect_bitwise_equal(two, one);
    expect_same_statistics(two, one, memory, law, 1e-8);
  }
}  // namespace

TEST(DistributedEquilibrium, StressControlledOnTwoRanksIsTheOneRankEquilibrium)
{
  expect_stress_controlled_agreement(prepared().pack, prepared().memory, prepared().law, 40e6);
}

namespace
{
  const pscreep_test::PreparedTestPack &prepared_cell()
  {
    static const pscreep_test::PreparedTestPack p(250, 3, Boundary::periodic);
    return p;
  }
}  // namespace

TEST(DistributedPack, APeriodicCellHasTheSerialGradientAndBoxTerms)
{
  const auto &p = prepared_cell();
  SpherePack pack = p.pack;
  pack.strain_affinely(1. - 2e-3);
  const double p_c = 1e7;
  PackEnergy serial(p.law, 0.1);
  serial.rebuild(pack, p.memory);
  serial.evaluate(pack, true);
  Eigen::VectorXd g_serial;
  serial.gradient(pack, true, p_c, g_serial);
  const Eigen::MatrixXd H_serial =
    Eigen::MatrixXd(serial.hessian(pack, true, p_c, true)).selfadjointView<Eigen::Lower>();

  DistributedPack slab(MPI_COMM_WORLD, pack, p.memory, 0.1 * pack.mean_radius());
  DistributedEnergy energy(slab, p.law, 0.1);
  energy.update();
  energy.evaluate(true);
  Eigen::VectorXd g;
  energy.gradient(true, p_c, g);
  const unsigned int L_dof = 3 * pack.size();
  EXPECT_LT(relative(energy.energy(true, p_c), serial.energy(pack, true, p_c)), 1e-12);
  EXPECT_LT(std::abs(g[g.size() - 1] - g_serial[L_dof]), 1e-9 * std::abs(g_serial[L_dof]));
  EXPECT_LT(relative(energy.pressure(), serial.pressure(pack)), 1e-12);
  // The L row of the gathered entries against the serial Hessian's, by input index.
  std::vector<DistributedEnergy::HessianEntry> entries;
  energy.hessian_entries(true, p_c, true, entries);
  double worst = 0., scale = 0.;
  unsigned int box_entries = 0;
  for (const auto &e : entries)
    if (e.row == L_dof)
      {
        unsigned int k = 0;  // the input index of the entry's sphere, by position
        const unsigned int i = e.column / 3 - slab.first_owned();
        if (e.column == L_dof)
          {
            // The serial regularising shift is 1e-9 of its largest diagonal, this one.
            EXPECT_LT(relative(e.value, H_serial(L_dof, L_dof)), 2e-9);
            continue;
          }
        while ((pack.position[k] - slab.local().position[i]).norm() > 0.) ++k;
        worst = std::max(worst, std::abs(e.value - H_serial(L_dof, 3 * k + e.column % 3)));
        scale = std::max(scale, std::abs(H_serial(L_dof, 3 * k + e.column % 3)));
        ++box_entries;
      }
  EXPECT_GT(slab.sum(box_entries), 30.);
  EXPECT_LT(slab.max(worst), 1e-9 * slab.max(scale));
}

TEST(DistributedEquilibrium, APeriodicCellOnTwoRanksIsTheOneRankEquilibrium)
{
  const auto &p = prepared_cell();
  expect_stress_controlled_agreement(p.pack, p.memory, p.law, 40e6);
  // And the serial solver's equilibrium, to the force tolerance.
  SpherePack serial = p.pack, two = p.pack;
  QuasiStaticEquilibrium(p.law, tight_settings()).solve_stress_controlled(serial, p.memory, 40e6);
  DistributedEquilibrium(MPI_COMM_WORLD, p.law, tight_settings()).solve_stress_controlled(two, p.memory, 40e6);
  expect_same_statistics(two, serial, p.memory, p.law, 1e-7);
}

TEST(DistributedEquilibrium, TheLoadingPathsOnTwoRanksAreTheSerialEquilibria)
{
  // The box unknown of some axes only: the axial length (oedometric) and the lateral ones
  // (the triaxial path's solves), in a box and in a cell, against the serial solver.
  for (const auto *p : {&prepared(), &prepared_cell()})
    for (const BoxAxes &axes : {BoxAxes(0., 0., 1.), BoxAxes(1., 1., 0.)})
      {
        SpherePack serial = p->pack, two = p->pack;
        // A small axial squeeze, which the packs take without rearranging.
        serial.strain_affinely(Eigen::Vector3d(1., 1., 0.9995));
        two.strain_affinely(Eigen::Vector3d(1., 1., 0.9995));
        QuasiStaticEquilibrium eq(p->law, tight_settings());
        eq.set_box_axes(axes);
        eq.solve_stress_controlled(serial, p->memory, 40e6);
        DistributedEquilibrium deq(MPI_COMM_WORLD, p->law, tight_settings());
        deq.set_box_axes(axes);
        const EquilibriumReport r = deq.solve_stress_controlled(two, p->memory, 40e6);
        EXPECT_LT(r.pressure_error, 1e-6);
        EXPECT_NEAR(r.axis_stress.cwiseProduct(axes).sum() / axes.sum(), 40e6, 1e-6 * 40e6);
        for (int a = 0; a < 3; ++a)
          {
            if (axes[a] == 0.)
              {
                EXPECT_EQ(two.box[a], serial.box[a]) << a;  // held
              }
            EXPECT_LT(relative(two.box[a], serial.box[a]), 1e-7) << a;
          }
        SCOPED_TRACE(std::string(boundary_name(p->pack.boundary)) + (axes[2] == 0. ? ", lateral axes" : ", axial"));
        expect_same_statistics(two, serial, p->memory, p->law, 1e-7);
      }
}

TEST(DistributedEquilibrium, TheMultigridSolverFindsTheSameEquilibrium)
{
  // 'Distributed linear solver = multigrid': the same FIRE path, a Newton finish whose
  // round-off follows the partition, the same equilibrium to the tolerance.
  const auto &p = prepared();
  EquilibriumParameters multigrid = tight_settings();
  multigrid.distributed_solver = "multigrid";
  SpherePack gathered = p.pack, by_multigrid = p.pack;
  const EquilibriumReport rg =
    DistributedEquilibrium(MPI_COMM_WORLD, p.law, tight_settings()).solve_stress_controlled(gathered, p.memory, 40e6);
  DistributedEquilibrium amg(MPI_COMM_WORLD, p.law, multigrid);
  const EquilibriumReport rm = amg.solve_stress_controlled(by_multigrid, p.memory, 40e6);
  EXPECT_LE(rm.max_unbalanced_force, 1e-9);
  EXPECT_EQ(rm.relaxation_iterations, rg.relaxation_iterations);
  EXPECT_GT(amg.counters().krylov_iterations, rm.iterations);  // CG: several per Newton step
  expect_same_statistics(by_multigrid, gathered, p.memory, p.law, 1e-8);
}

TEST(DistributedEquilibrium, TwoThousandSpheresOnTwoRanksAreTheOneRankEquilibrium)
{
  ASSERT_EQ(tiled().pack.size(), 2000u);
  expect_stress_controlled_agreement(tiled().pack, tiled().memory, prepared().law, 40e6);
}

TEST(DistributedEquilibrium, Tiling2000AfterASmallStrainOnTwoRanksIsTheOneRankEquilibrium)
{
  // The quick 2000-sphere case: the tiling contracted by 1e-4 (strain control) does not
  // rearrange, and takes ~500 FIRE iterations (the 40 MPa case, 1e4 FIRE iterations and
  // Newton with shifts, tens of seconds under mpirun, is the test of its own).
  ASSERT_EQ(tiled().pack.size(), 2000u);
  SpherePack serial = tiled().pack, one = serial, two = serial;
  for (SpherePack *pack : {&serial, &one, &two}) pack->strain_affinely(1. - 1e-4);
  const auto &m = tiled().memory;
  const auto &law = prepared().law;
  const EquilibriumReport rs = QuasiStaticEquilibrium(law, tight_settings()).solve_strain_controlled(serial, m);
  const EquilibriumReport r1 =
    DistributedEquilibrium(MPI_COMM_SELF, law, tight_settings()).solve_strain_controlled(one, m);
  const EquilibriumReport r2 =
    DistributedEquilibrium(MPI_COMM_WORLD, law, tight_settings()).solve_strain_controlled(two, m);
  for (const EquilibriumReport *r : {&rs, &r1, &r2}) EXPECT_LE(r->max_unbalanced_force, 1e-9);
  EXPECT_EQ(r1.relaxation_iterations, r2.relaxation_iterations);
  EXPECT_GT(r2.pressure, 1e4);
  expect_same_statistics(two, one, m, law, 1e-8);
  expect_same_statistics(two, serial, m, law, 1e-8);
}

TEST(DistributedEquilibrium, StrainControlledAgreesWithOneRankAndTheSerialSolver)
{
  // A small contraction that loads the prepared flats without rearranging the pack: there
  // the serial solver, whose sums run in another order, finds the same equilibrium too.
  const auto &p = prepared();
  SpherePack serial = p.pack, one = p.pack, two = p.pack;
  for (SpherePack *pack : {&serial, &one, &two}) pack->strain_affinely(1. - 1e-4);
  const EquilibriumReport rs =
    QuasiStaticEquilibrium(p.law, tight_settings()).solve_strain_controlled(serial, p.memory);
  const EquilibriumReport r1 =
    DistributedEquilibrium(MPI_COMM_SELF, p.law, tight_settings()).solve_strain_controlled(one, p.memory);
  const EquilibriumReport r2 =
    DistributedEquilibrium(MPI_COMM_WORLD, p.law, tight_settings()).solve_strain_controlled(two, p.memory);
  for (const EquilibriumReport *r : {&rs, &r1, &r2}) EXPECT_LE(r->max_unbalanced_force, 1e-9);
  EXPECT_GT(r2.pressure, 0.);
  expect_same_statistics(two, one, p.memory, p.law, 1e-8);
  expect_same_statistics(two, serial, p.memory, p.law, 1e-8);
}

namespace
{
  /// The preparation of a new 60-sphere pack (jamming, one cycle, flats) with the solvers on `comm`.
  PreparationResult prepare_on(MPI_Comm comm, SpherePack &pack, ContactMemoryMap &memory, ContactLaw &law_after)
  {
    PackParameters s;
    s.n_spheres = 60;
    s.seed = 2;
    pack = generate_random_pack(s);
    PreparationParameters ps;
    ps.cycles = 1;
    const EquilibriumParameters es = tight_settings();
    const Material q;
    PackPreparation prep(
      ps, {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), 0.}, es,
      [&](const ContactLaw &law) { return std::make_unique<DistributedEquilibrium>(comm, law, es); });
    const PreparationResult r = prep.run(pack, memory);
    law_after = prep.law_after_preparation();
    return r;
  }
}  // namespace

TEST(DistributedPreparation, TwoRanksPrepareThePackOneRankPrepares)
{
  // FIRE's path and the Newton finish of each stage are the same on any number of ranks, so the
  // whole protocol (jamming, cycles, flats) gives the same bits.
  SpherePack one, two;
  ContactMemoryMap m1, m2;
  ContactLaw law;
  const PreparationResult r1 = prepare_on(MPI_COMM_SELF, one, m1, law), r2 = prepare_on(MPI_COMM_WORLD, two, m2, law);
  ASSERT_EQ(r1.stages.size(), r2.stages.size());
  EXPECT_EQ(r1.jamming_increments, r2.jamming_increments);
  for (std::size_t k = 0; k < r1.stages.size(); ++k)
    {
      EXPECT_LT(relative(r2.stages[k].porosity, r1.stages[k].porosity), 1e-8) << r1.stages[k].label;
      EXPECT_EQ(r2.stages[k].contacts, r1.stages[k].contacts) << r1.stages[k].label;
    }
  EXPECT_EQ(r2.flats_assigned, r1.flats_assigned);
  EXPECT_GT(r2.flats_assigned, 0u);
  EXPECT_EQ(m2.size(), m1.size());
  expect_bitwise_equal(two, one);
  expect_same_statistics(two, one, m1, law, 1e-8);
}

#include "../mpi_test_main.h"

TEST(DistributedEquilibrium, TheFirstRankAloneReportsProgressAndTheSolveIsUnchanged)
{
  // A line after every iteration on the first rank, none on the others; the solve is the one
  // without progress lines, bitwise.
  const auto &p = prepared();
  SpherePack quiet = p.pack, verbose = p.pack;
  EquilibriumParameters s = tight_settings();
  s.progress_interval = 0.;
  const EquilibriumReport rq =
    DistributedEquilibrium(MPI_COMM_WORLD, p.law, s).solve_stress_controlled(quiet, p.memory, 40e6);
  s.progress_interval = 1e-12;
  testing::internal::CaptureStderr();
  const EquilibriumReport rv =
    DistributedEquilibrium(MPI_COMM_WORLD, p.law, s).solve_stress_controlled(verbose, p.memory, 40e6);
  const std::string printed = testing::internal::GetCapturedStderr();
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      const std::string label = "equilibrium of 250 spheres on " + std::to_string(ranks) + " ranks: ";
      EXPECT_NE(printed.find(label + "FIRE iteration 1 "), std::string::npos) << printed.substr(0, 400);
      EXPECT_NE(printed.find("Newton iteration 0 "), std::string::npos);
    }
  else EXPECT_EQ(printed, "");
  EXPECT_EQ(rq.relaxation_iterations, rv.relaxation_iterations);
  EXPECT_EQ(rq.iterations, rv.iterations);
  EXPECT_EQ(quiet.box[0], verbose.box[0]);
  for (std::size_t i = 0; i < quiet.size(); ++i) EXPECT_EQ(quiet.position[i], verbose.position[i]) << i;
}
