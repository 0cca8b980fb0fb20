#include "progress.h"

#include <cstdio>

namespace pscreep
{
  ProgressClock::ProgressClock(double interval_seconds)
      : interval_(interval_seconds), start_(std::chrono::steady_clock::now()), last_(start_)
  {
  }

  bool ProgressClock::due()
  {
    if (interval_ <= 0.) return false;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return false;
    last_ = now;
    return true;
  }

  double ProgressClock::seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  ProgressReporter::ProgressReporter(std::string label, double interval_seconds)
      : label_(std::move(label)), clock_(interval_seconds)
  {
  }

  void ProgressReporter::print(double t, double strain, double eta) const
  {
    if (eta >= 0.)
      std::fprintf(stderr, "%s: t = %.4e s  strain = %.5f  wall %.1f s  ETA %.1f s\n", label_.c_str(), t, strain,
                   wall_seconds(), eta);
    else
      std::fprintf(stderr, "%s: t = %.4e s  strain = %.5f  wall %.1f s  done\n", label_.c_str(), t, strain,
                   wall_seconds());
  }

  void ProgressReporter::update(double simulated_time, double strain, double fraction_done)
  {
    if (!clock_.due()) return;
    const double wall = wall_seconds();
    const double eta = fraction_done > 1e-6 ? wall * (1. - fraction_done) / fraction_done : 0.;
    print(simulated_time, strain, eta);
  }

  void ProgressReporter::finish(double simulated_time, double strain) { print(simulated_time, strain, -1.); }

  SolveProgress::SolveProgress(std::string label, double interval_seconds)
      : label_(std::move(label)), clock_(interval_seconds)
  {
  }

  void SolveProgress::iteration(const char *method, unsigned int iteration, double max_force, double box_residual,
                                double target)
  {
    if (!clock_.due()) return;
    std::fprintf(stderr, "%s: %s iteration %u  max force %.2e N  box %.2e N  target %.1e N  wall %.1f s\n",
                 label_.c_str(), method, iteration, max_force, box_residual, target, clock_.seconds());
  }
}  // namespace pscreep
