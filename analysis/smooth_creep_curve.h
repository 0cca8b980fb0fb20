// eps(t), phi(t) and d eps/dt of one run by smooth differentiation of its dense output:
// local weighted quadratic fits of ln eps against ln t (LOESS with tricube weights). A pure
// power law eps = A t^xi is reproduced exactly (its log-log graph is a line), and the rate is
// d eps/dt = (d ln eps / d ln t) eps / t, never a finite difference of the steps.
//
// Window rule: the fit at ln t0 uses the recorded states with |ln t - ln t0| <= h, where h is
// the larger of `half_width_decades` (default 0.1 decade) and the half-width that holds the
// `minimum_points` (default 9) nearest states. States with t <= 0 or eps <= 0 (the loaded
// start, eps = 0 at t = 0) are not used.
#pragma once

#include <cmath>
#include <vector>

namespace pscreep::analysis
{
  struct SmoothingParameters
  {
    double half_width_decades = 0.1;
    unsigned int minimum_points = 9;
  };

  class SmoothCreepCurve
  {
  public:
    /// `porosity` may be empty (1-D chains). Throws InputError if fewer than minimum_points
    /// states have t > 0 and eps > 0.
    SmoothCreepCurve(const std::vector<double> &time, const std::vector<double> &strain,
                     const std::vector<double> &porosity, const SmoothingParameters &settings);

    double first_time() const { return u_.empty() ? 0. : std::exp(u_.front()); }
    double last_time() const { return u_.empty() ? 0. : std::exp(u_.back()); }
    bool has_porosity() const { return !phi_.empty(); }

    double strain(double t) const;
    /// d ln eps / d ln t (the local power-law exponent).
    double log_slope(double t) const;
    double strain_rate(double t) const;  // 1/s
    double porosity(double t) const;
    /// The first time at which the recorded strain reaches `eps` (log-log interpolation
    /// between recorded states); 0 if the first used state is already at or above it, -1 if
    /// it is never reached. A run that ends within 1e-9 (relative) below `eps` reaches it
    /// (runs stopped at a strain level end there to rounding).
    double time_at_strain(double eps) const;

    /// n_per_decade log-uniform times from first_time() to last_time(), both included.
    std::vector<double> log_grid(unsigned int n_per_decade) const;

  private:
    std::vector<double> u_, log_eps_, phi_;  // ln t, ln eps, porosity at the used states
    SmoothingParameters settings_;
    /// Value and first derivative at u0 of the local weighted quadratic fit of y(u).
    void local_fit(const std::vector<double> &y, double u0, double &value, double &derivative) const;
  };
}  // namespace pscreep::analysis
