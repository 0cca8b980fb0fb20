// Part 2 benchmark (label bench): three cases of the calibration matrix (R = 40 um, N = 0.5 N,
// from a Hertz contact to Delta u = 0.1 R at default accuracy): the two 873 K grain-grain
// examples (f_r = 1 and 1e-3) and a grain on a wall at 823 K, f_r = 1e-3. Prints the cost
// (steps, rejected steps, wall and CPU time) and the times to reach the convergence levels of
// the calibration. Target: <= 2 min each, rejected steps < 10 %.
// test_contact_evolution_convergence (label heavy) gives the discretisation error of those times.
#include "evolution_study.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace pscreep;
using namespace pscreep::contact_fem;
using namespace evolution_study;

namespace
{
  struct Case
  {
    const char *label;
    ContactFamily family;
    double temperature, fr;
  };
  const Case cases[] = {{"grain-grain 873 K f_r = 1", ContactFamily::grain_grain, 873., 1.},
                        {"grain-grain 873 K f_r = 1e-3", ContactFamily::grain_grain, 873., 1e-3},
                        {"grain-wall 823 K f_r = 1e-3", ContactFamily::grain_wall, 823., 1e-3}};

  EvolutionParameters parameters(const Case &c)
  {
    EvolutionParameters p;
    p.geometry.family = c.family;
    p.temperature = c.temperature;
    p.retardation_fr = c.fr;
    p.profile_delta_u = {};
    return p;
  }
}  // namespace

TEST(BenchContactEvolution, HertzToTenthOfR)
{
  for (const Case &c : cases)
    {
      const StudyRun r = run(parameters(c));
      print(c.label, r);
      const EvolutionSeries &s = r.result.series;
      std::printf("   t = %.4e s, Delta u = %.4e m, a = %.3e -> %.3e m, a0 = %.3e m, FEM/eq7 %.3f -> %.3f, "
                  "%.4f s per step\n",
                  s.time.back(), s.delta_u.back(), s.contact_radius.front(), s.contact_radius.back(),
                  s.flat_radius.back(), s.rate_ratio.front(), s.rate_ratio.back(),
                  r.result.wall_seconds / r.result.steps);
      EXPECT_EQ(r.result.stop_reason, "stop Delta u");
      EXPECT_LT(r.result.wall_seconds, 120.);
      EXPECT_LT(r.rejection_rate(), 0.1);
    }
}
