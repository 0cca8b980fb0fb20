// Performance of the aggregate model (label bench; prints times and ratios to the targets):
//  1. 240 spheres: preparation (two cycles) + dry compaction to 120 MPa (target <= 5 s);
//  2. one stress-controlled equilibrium solve (40 -> 80 MPa) against n: lattice packs of
//     ~240, 1e3 and 1e4 equal spheres (time per solve, Newton iterations);
//  3. 3-D creep of the prepared 240 pack at 80 MPa, 873 K, f_r = 1 to phi = 0.15 (target <= 60 s).
#include "../../aggregate_dem/aggregate_creep.h"
#include "../../laws/eq7_rate_law.h"
#include "../../aggregate_dem/compaction.h"
#include "../../aggregate_dem/preparation.h"
#include "../../common/material.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace pscreep;
using namespace pscreep::laws;
using namespace pscreep::aggregate_dem;

namespace
{
  double since(std::chrono::steady_clock::time_point t0)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ContactLaw quartz(double a0)
  {
    const Material q;
    return {q.contact_modulus_grain_grain(), q.contact_modulus_grain_wall(), a0};
  }
  SpherePack prepared240;
  ContactMemoryMap memory240;
}  // namespace

TEST(Bench, Prepare240AndCompact)
{
  const auto t0 = std::chrono::steady_clock::now();
  prepared240 = generate_random_pack(PackParameters());
  PackPreparation prep(PreparationParameters(), quartz(0.), EquilibriumParameters());
  const PreparationResult r = prep.run(prepared240, memory240);
  const double t_prep = since(t0);
  SpherePack pack = prepared240;
  QuasiStaticEquilibrium eq(prep.law_after_preparation(), EquilibriumParameters());
  const auto t1 = std::chrono::steady_clock::now();
  const auto records = dry_compaction(pack, memory240, eq, CompactionParameters());
  const double t_comp = since(t1);
  std::printf("BENCH prepare240: preparation %.2f s (%lu iterations, %u jamming increments), compaction %.2f s "
              "(%lu iterations); total %.2f s = %.2f x the 5 s target\n",
              t_prep, r.equilibrium_iterations, r.jamming_increments, t_comp, eq.total_iterations(), t_prep + t_comp,
              (t_prep + t_comp) / 5.);
  for (const auto &c : records)
    std::printf("BENCH   p_c = %5.0f MPa  porosity %.4f  contacts %u  Z %.3f  Z_nr %.3f  rattlers %u\n",
                c.target_pressure / 1e6, c.statistics.porosity, c.statistics.n_contacts, c.statistics.coordination,
                c.statistics.coordination_without_rattlers, c.statistics.n_rattlers);
}

TEST(Bench, OneSolveScaling)
{
  for (unsigned int m : {6u, 10u, 22u})
    {
      const double r = 40e-6;
      SpherePack pack;
      pack.box.setConstant(m * 2. * r * (1. - 1e-3));
      const double s = pack.box[0] / m;
      for (unsigned int a = 0; a < m; ++a)
        for (unsigned int b = 0; b < m; ++b)
          for (unsigned int c = 0; c < m; ++c)
            {
              pack.radius.push_back(r);
              pack.position.emplace_back(s * (a + 0.5) + 1e-8 * std::sin(a + 3. * b), s * (b + 0.5),
                                         s * (c + 0.5) - 1e-8 * std::cos(c + 2. * a));
            }
      ContactMemoryMap memory(pack.size());
      const ContactLaw law = quartz(0.2e-6);
      for (const ContactForce &f : find_contacts(pack, memory, quartz(0.)))
        memory.remember(pack, f.i, f.j, 2e-6,
                        f.j >= pack.size() ? std::sqrt(r * r - 4e-12) : 2. * std::sqrt(r * r - 4e-12));
      QuasiStaticEquilibrium eq(law, EquilibriumParameters());
      eq.solve_stress_controlled(pack, memory, 40e6);
      const auto t0 = std::chrono::steady_clock::now();
      const EquilibriumReport rep = eq.solve_stress_controlled(pack, memory, 80e6);
      const double t = since(t0);
      std::printf("BENCH solve n = %6zu: %.3f s, %u iterations, %.4f s per iteration, residual %.2e N\n", pack.size(),
                  t, rep.iterations, t / std::max(1u, rep.iterations), rep.max_unbalanced_force);
    }
}

TEST(Bench, Creep240To015)
{
  ASSERT_GT(prepared240.size(), 0u);
  const Material q;
  Eq7RateLaw law;
  CreepParameters s;
  AggregateCreep creep(prepared240, memory240, quartz(0.2e-6), EquilibriumParameters(), law, q.kinetics(873., 1.), s);
  const auto t0 = std::chrono::steady_clock::now();
  creep.setup();
  creep.run("", nullptr, [](const std::string &) {});
  const double t = since(t0);
  const auto sum = creep.summary();
  const double steps = sum["steps"].get<double>();
  std::printf("BENCH creep240: %.1f s to phi = %.3f (t = %.4g s), %g steps (%g rejected), %g equilibrium iterations, "
              "%.4f s per step; %.2f x the 60 s target\n",
              t, creep.series().last("porosity"), creep.series().last("time"), steps,
              sum["rejected_steps"].get<double>(), sum["equilibrium_iterations"].get<double>(), t / steps, t / 60.);
}
