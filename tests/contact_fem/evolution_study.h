// Helpers shared by the evolution benchmark and the heavy convergence study: the time at which
// the centre convergence reaches given levels, and the cost of a run (steps, rejected steps,
// wall and CPU time).
#pragma once

#include "../../contact_fem/contact_evolution.h"

#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace evolution_study
{
  using namespace pscreep::contact_fem;

  /// The levels of the calibration report (examples/calibration_quartz.prm), fractions of R.
  inline const std::vector<double> convergence_levels = {0.0025, 0.025, 0.05, 0.075};

  /// First time at which the convergence series reaches `level` (m), linear between steps;
  /// -1 if it never does.
  inline double time_at_convergence(const EvolutionSeries &s, double level)
  {
    for (std::size_t i = 1; i < s.size(); ++i)
      if (s.convergence[i] >= level)
        return s.time[i - 1] +
               (s.time[i] - s.time[i - 1]) * (level - s.convergence[i - 1]) / (s.convergence[i] - s.convergence[i - 1]);
    return -1.;
  }

  struct StudyRun
  {
    EvolutionResult result;
    double cpu_seconds = 0.;
    std::vector<double> level_times;  // s, one per convergence level

    double rejection_rate() const
    {
      return double(result.rejected_steps) / double(result.steps + result.rejected_steps);
    }
  };

  inline StudyRun run(const EvolutionParameters &p)
  {
    StudyRun r;
    const std::clock_t start = std::clock();
    r.result = run_contact_evolution(p);
    r.cpu_seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    for (const double level : convergence_levels)
      r.level_times.push_back(time_at_convergence(r.result.series, level * p.geometry.grain_radius));
    return r;
  }

  inline void print(const std::string &label, const StudyRun &r)
  {
    std::printf("%-34s steps %5u rejected %4u (%4.1f %%) remeshes %u  wall %6.1f s  cpu %6.1f s  t(levels) =",
                label.c_str(), r.result.steps, r.result.rejected_steps, 100. * r.rejection_rate(), r.result.remeshes,
                r.result.wall_seconds, r.cpu_seconds);
    for (const double t : r.level_times) std::printf(" %.6e", t);
    std::printf(" s\n");
  }

  /// Largest |t_a / t_b - 1| over the convergence levels.
  inline double max_relative_change(const StudyRun &a, const StudyRun &b)
  {
    double d = 0.;
    for (std::size_t k = 0; k < a.level_times.size(); ++k)
      d = std::max(d, std::abs(a.level_times[k] / b.level_times[k] - 1.));
    return d;
  }
}  // namespace evolution_study
