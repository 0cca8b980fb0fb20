#include "smooth_creep_curve.h"

#include "../common/input_error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace pscreep::analysis
{
  SmoothCreepCurve::SmoothCreepCurve(const std::vector<double> &time, const std::vector<double> &strain,
                                     const std::vector<double> &porosity, const SmoothingParameters &settings)
      : settings_(settings)
  {
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] > 0. && strain[i] > 0.)
        {
          u_.push_back(std::log(time[i]));
          log_eps_.push_back(std::log(strain[i]));
          if (!porosity.empty()) phi_.push_back(porosity[i]);
        }
    if (u_.size() < std::max(3u, settings_.minimum_points))
      throw InputError("fewer than " + std::to_string(std::max(3u, settings_.minimum_points)) +
                       " recorded states with t > 0 and strain > 0: cannot differentiate");
  }

  void SmoothCreepCurve::local_fit(const std::vector<double> &y, double u0, double &value, double &derivative) const
  {
    // Half-width: at least the set one, and wide enough for the minimum_points nearest states.
    std::vector<double> d(u_.size());
    for (std::size_t i = 0; i < u_.size(); ++i) d[i] = std::abs(u_[i] - u0);
    std::vector<double> sorted = d;
    const std::size_t k = std::min<std::size_t>(settings_.minimum_points, sorted.size()) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    const double h = 1.0001 * std::max(settings_.half_width_decades * std::log(10.), sorted[k]);
    // Weighted least squares of y = c0 + c1 x + c2 x^2, x = (u - u0)/h, tricube weights.
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < u_.size(); ++i)
      {
        if (d[i] > h) continue;
        const double x = (u_[i] - u0) / h;
        const double w = std::pow(1. - std::pow(d[i] / h, 3), 3);
        const Eigen::Vector3d phi(1., x, x * x);
        A += w * phi * phi.transpose();
        b += w * y[i] * phi;
      }
    const Eigen::Vector3d c = A.ldlt().solve(b);
    value = c[0];
    derivative = c[1] / h;
  }

  double SmoothCreepCurve::strain(double t) const
  {
    double v, dv;
    local_fit(log_eps_, std::log(t), v, dv);
    return std::exp(v);
  }

  double SmoothCreepCurve::log_slope(double t) const
  {
    double v, dv;
    local_fit(log_eps_, std::log(t), v, dv);
    return dv;
  }

  double SmoothCreepCurve::strain_rate(double t) const
  {
    double v, dv;
    local_fit(log_eps_, std::log(t), v, dv);
    return dv * std::exp(v) / t;
  }

  double SmoothCreepCurve::porosity(double t) const
  {
    if (phi_.empty()) return std::nan("");
    double v, dv;
    local_fit(phi_, std::log(t), v, dv);
    return v;
  }

  double SmoothCreepCurve::time_at_strain(double eps) const
  {
    // A run stopped at a strain level ends there only to the location tolerance of its
    // stop (~1e-13): a relative shortfall below 1e-9 counts as reaching it.
    const double le = std::log(eps), reached = le - 1e-9;
    if (log_eps_.front() >= le) return 0.;
    for (std::size_t i = 1; i < u_.size(); ++i)
      if (log_eps_[i] >= reached)
        {
          const double s = std::min(1., (le - log_eps_[i - 1]) / (log_eps_[i] - log_eps_[i - 1]));
          return std::exp(u_[i - 1] + s * (u_[i] - u_[i - 1]));
        }
    return -1.;
  }

  std::vector<double> SmoothCreepCurve::log_grid(unsigned int n_per_decade) const
  {
    const double decades = (u_.back() - u_.front()) / std::log(10.);
    const std::size_t n = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(decades * n_per_decade)) + 1);
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = std::exp(u_.front() + (u_.back() - u_.front()) * i / (n - 1.));
    return t;
  }
}  // namespace pscreep::analysis
