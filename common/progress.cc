#include "progress.h"

#include <cstdio>

namespace pscreep
{
  ProgressReporter::ProgressReporter(std::string label, double interval_seconds)
    : label_(std::move(label)), interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()), last_(start_)
  {}

  double ProgressReporter::wall_seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void ProgressReporter::print(double t, double strain, double eta) const
  {
    if (eta >= 0.)
      std::fprintf(stderr, "%s: t = %.4e s  strain = %.5f  wall %.1f s  ETA %.1f s\n",
                   label_.c_str(), t, strain, wall_seconds(), eta);
    else
      std::fprintf(stderr, "%s: t = %.4e s  strain = %.5f  wall %.1f s  done\n", label_.c_str(),
                   t, strain, wall_seconds());
  }

  void ProgressReporter::update(double simulated_time, double strain, double fraction_done)
  {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double wall = wall_seconds();
    const double eta = fraction_done > 1e-6 ? wall * (1. - fraction_done) / fraction_done : 0.;
    print(simulated_time, strain, eta);
  }

  void ProgressReporter::finish(double simulated_time, double strain)
  {
    print(simulated_time, strain, -1.);
  }
}  // namespace pscreep

namespace pscreep
{
  SolveProgress::SolveProgress(std::string label, double interval_seconds)
    : label_(std::move(label)), interval_(interval_seconds), start_(std::chrono::steady_clock::now()), last_(start_)
  {}

  void SolveProgress::iteration(const char *method, unsigned int iteration, double max_force, double box_residual,
                                double target)
  {
    if (interval_ <= 0.) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    ++lines_;
    std::fprintf(stderr, "%s: %s iteration %u  max force %.2e N  box %.2e N  target %.1e N  wall %.1f s\n",
                 label_.c_str(), method, iteration, max_force, box_residual, target,
                 std::chrono::duration<double>(now - start_).count());
  }
}  // namespace pscreep
