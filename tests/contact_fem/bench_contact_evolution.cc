// Part 2 benchmark (label bench): the two 873 K examples (R = 40 um, N = 0.5 N, f_r = 1 and
// 1e-3) from a Hertz contact to Delta u = 0.1 R at default accuracy. Target: <= 2 min each.
#include "../../contact_fem/contact_evolution.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace pscreep::contact_fem;

TEST(BenchContactEvolution, HertzToTenthOfR)
{
  for (const double fr : {1., 1e-3})
    {
      EvolutionParameters p;
      p.retardation_fr = fr;
      p.profile_delta_u = {};
      const EvolutionResult r = run_contact_evolution(p);
      const EvolutionSeries &s = r.series;
      std::printf("f_r = %g: %u steps (%u rejected, %u re-meshes), %.2f s wall, %.4f s per step; t = %.4e s, "
                  "Delta u = %.4e m, a = %.3e -> %.3e m, a0 = %.3e m, FEM/eq7 %.3f -> %.3f\n",
                  fr, r.steps, r.rejected_steps, r.remeshes, r.wall_seconds, r.wall_seconds / r.steps, s.time.back(),
                  s.delta_u.back(), s.contact_radius.front(), s.contact_radius.back(), s.flat_radius.back(),
                  s.rate_ratio.front(), s.rate_ratio.back());
      for (std::size_t i = 0; i < s.size(); i += std::max<std::size_t>(1, s.size() / 12))
        std::printf("   t %.4e s  Delta u/R %.4f  a/R %.4f  a0/R %.4f  mean stress %.3e Pa  FEM rate %.4e  eq7 %.4e  ratio %.4f\n",
                    s.time[i], s.delta_u[i] / 40e-6, s.contact_radius[i] / 40e-6, s.flat_radius[i] / 40e-6,
                    s.mean_stress[i], s.fem_rate[i], s.eq7_rate[i], s.rate_ratio[i]);
      EXPECT_EQ(r.stop_reason, "stop Delta u");
      EXPECT_LT(r.wall_seconds, 120.);
    }
}
