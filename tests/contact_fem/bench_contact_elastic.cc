// Part 1 benchmark (label bench): time of one elastic contact solve at the default accuracy
// (setup = mesh + assembly + factorisation + surface compliance; solve = active set), and how
// it grows with refinement. Target: <= 0.5 s on one core at 1% accuracy.
#include "contact_test_utils.h"

#include <gtest/gtest.h>

using namespace contact_test;

TEST(BenchContactElastic, OneSolveAndRefinement)
{
  const Material q;
  const ContactGeometry g = geometry(ContactFamily::grain_grain, 0.);
  double t_default = 0.;
  for (const double aR : {0.01, 0.1, 0.3})
    for (const double n : {25., 50., 100., 200.})
      {
        ElasticContact c(g, q, mesh(n, 0.15, 1.), ContactSolverParameters());
        const ElasticLoadResult r = c.solve_force(force_for_radius(g, q, aR * g.grain_radius));
        std::printf("a/R %.2f  elements/a %4.0f  cells %6u  dofs %6u  surface nodes %4u  setup %.4f s  "
                    "active-set solve %.5f s  total %.4f s  err a %+.3f%%\n",
                    aR, n, r.n_cells, r.n_dofs, r.n_surface_nodes, r.setup_seconds, r.solve_seconds,
                    r.setup_seconds + r.solve_seconds, 100. * errors(r).radius);
        if (n == 50. && aR == 0.1) t_default = r.setup_seconds + r.solve_seconds;
      }
  std::printf("default mesh (50 elements per contact radius), a/R = 0.1: %.3f s per solve (target 0.5 s)\n", t_default);
  EXPECT_LT(t_default, 0.5);
}
