// Multigrid CG iterations of Newton's linear solve against the pack size (docs/distributed_scaling.md,
// "Scaling model"): for k^3 mirror tilings of a prepared 250-sphere pack, contracted by 1e-4
// and brought to equilibrium (strain control), the Hessian (Newton's, with the geometric terms)
// is solved for a fixed right-hand side with AmgConjugateGradient, unshifted first and then with
// Newton's tenfold growing shifts until CG meets no negative curvature. Prints one row per k:
// n, ranks, the shift that was needed (in units of the stiffness scale), the CG iterations of
// each attempt, the multigrid set-up and solve times of the last one. Fails (exit 1) if no
// shift up to 1e-2 of the scale gives a converged solve. Label bench, run under mpirun -np 2.
#include "prepared_test_pack.h"

#include "../../aggregate_dem/distributed/distributed_equilibrium.h"
#include "../../aggregate_dem/mirror_tiling.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  using namespace pscreep;
  using namespace pscreep::aggregate_dem;

  double seconds_since(std::chrono::steady_clock::time_point t0)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// One row of the table; false if no shift gave a converged solve.
  bool measure(const pscreep_test::PreparedTestPack &base, unsigned int k, bool print)
  {
    SpherePack pack;
    ContactMemoryMap memory;
    mirror_tiling(base.pack, base.memory, k, pack, memory);
    pack.strain_affinely(1. - 1e-4);
    const EquilibriumParameters settings;
    DistributedEquilibrium(MPI_COMM_WORLD, base.law, settings).solve_strain_controlled(pack, memory);

    DistributedPack slab(MPI_COMM_WORLD, pack, memory, settings.skin * pack.mean_radius());
    DistributedEnergy energy(slab, base.law, settings.skin);
    energy.update();
    energy.evaluate(false);
    dealii::TrilinosWrappers::SparseMatrix H;
    dealii::TrilinosWrappers::MPI::Vector box_column, b, x;
    double box_diagonal = 0.;
    energy.hessian(false, 0., true, 0., H, box_column, box_diagonal);
    const double scale = energy.stiffness_scale();
    // A fixed, smooth-free right-hand side: sin of the global unknown's index (N).
    b.reinit(slab.owned_dofs(), slab.communicator());
    for (unsigned int r = 0; r < 3 * slab.n_owned(); ++r)
      b[3 * slab.first_owned() + r] = std::sin(1. + 3 * slab.first_owned() + r);
    b.compress(dealii::VectorOperation::insert);
    x.reinit(b);

    AmgConjugateGradient cg(settings.linear_solver.relative_tolerance, 2000);
    std::ostringstream attempts;
    double mu = 0., setup = 0., solve = 0.;
    bool ok = false;
    for (;;)
      {
        energy.hessian(false, 0., true, mu, H, box_column, box_diagonal);
        auto t0 = std::chrono::steady_clock::now();
        cg.initialize(H);
        setup = seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        ok = cg.solve(b, x);
        solve = seconds_since(t0);
        attempts << (attempts.tellp() > 0 ? " " : "") << cg.last_iterations() << (ok ? "" : "x");
        if (ok || mu > 1e-2 * scale) break;
        mu = mu == 0. ? 1e-8 * scale : 10. * mu;
      }
    if (print)
      std::cout << std::setw(8) << pack.size() << std::setw(4) << slab.n_ranks() << std::setw(10)
                << std::setprecision(1) << std::scientific << mu / scale << std::defaultfloat << "   " << std::setw(28)
                << std::left << attempts.str() << std::right << std::setprecision(3) << std::setw(8) << setup
                << std::setw(8) << solve << std::setw(8) << slab.n_ghosts() << "\n";
    return ok;
  }
}  // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool print = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::vector<unsigned int> tilings{1, 2, 3, 4, 6};
  if (argc > 1)
    {
      tilings.clear();
      for (int a = 1; a < argc; ++a) tilings.push_back(std::atoi(argv[a]));
    }
  const pscreep_test::PreparedTestPack base(250, 3);
  if (print)
    std::cout << "       n   P  shift/k_max  CG iterations per attempt (x: failed)  setup(s) solve(s) ghosts(rank 0)\n";
  bool all = true;
  for (unsigned int k : tilings) all = measure(base, k, print) && all;
  return all ? 0 : 1;
}
