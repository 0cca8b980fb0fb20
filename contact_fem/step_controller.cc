#include "step_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pscreep
{
  namespace contact_fem
  {
    namespace
    {
      // Gustafsson's PI exponents for an error estimate of order 2 in dt.
      constexpr double k_integral = 0.3 / 2., k_proportional = 0.4 / 2.;
      constexpr double tiny_ratio = 1e-3;
    }  // namespace

    bool StepController::acceptable(const StepMeasurement &m)
    {
      return m.converged && m.increment_ratio <= 1.5 && m.error_ratio <= 1.;
    }

    void StepController::remember_stiffness(double step, const StepMeasurement &m)
    {
      if (!(m.contraction > 0.)) return;
      stiffness[next_stiffness] = m.contraction / step;
      next_stiffness = (next_stiffness + 1) % stiffness_memory;
    }

    double StepController::linear_bounds_factor(double step, const StepMeasurement &m) const
    {
      double f = safety / std::max(m.increment_ratio, tiny_ratio);
      const double C = *std::max_element(stiffness.begin(), stiffness.end());
      if (C > 0.) f = std::min(f, target_contraction / (C * step));
      return f;
    }

    double StepController::after_accept(double step, double growth_base, const StepMeasurement &m)
    {
      remember_stiffness(step, m);
      // A step shortened to hit an output time is measured as if it had been the planned one.
      const double s = growth_base / step;
      StepMeasurement planned = m;
      planned.increment_ratio *= s;
      planned.error_ratio *= s * s;
      const double r = std::max(planned.error_ratio, tiny_ratio);
      const double r_previous = previous_error_ratio > 0. ? previous_error_ratio : r;
      const double f_error = std::pow(safety / r, k_integral) * std::pow(r_previous / r, k_proportional);
      const double f = std::min({linear_bounds_factor(growth_base, planned), f_error, rejected_last ? 1. : max_growth});
      previous_error_ratio = r;
      rejected_last = false;
      return growth_base * f;
    }

    double StepController::after_reject(double step, const StepMeasurement &m)
    {
      rejected_last = true;
      remember_stiffness(step, m);
      double f = 0.25;  // a solver failed before anything was measured
      if (m.converged)
        f = std::min(linear_bounds_factor(step, m), std::sqrt(safety / std::max(m.error_ratio, tiny_ratio)));
      else if (m.contraction > 0.)
        f = linear_bounds_factor(step, m);  // the contraction bound, with this attempt's C in the memory
      return step * std::clamp(f, min_factor, max_reject_factor);
    }

    std::vector<double> StepController::state() const
    {
      std::vector<double> s = {previous_error_ratio, double(rejected_last), double(next_stiffness)};
      s.insert(s.end(), stiffness.begin(), stiffness.end());
      return s;
    }

    void StepController::set_state(const std::vector<double> &s)
    {
      if (s.size() != state_size || !(s[2] >= 0. && s[2] < stiffness_memory))
        throw std::invalid_argument("step controller state of the wrong size");
      previous_error_ratio = s[0];
      rejected_last = s[1] != 0.;
      next_stiffness = static_cast<unsigned int>(s[2]);
      std::copy(s.begin() + 3, s.end(), stiffness.begin());
    }
  }  // namespace contact_fem
}  // namespace pscreep
