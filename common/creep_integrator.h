// Time integration of the creep DAE: the state is the dissolved thickness Delta u of every
// contact; mechanical equilibrium is solved inside the rate function at every stage.
// Bogacki-Shampine 3(2) embedded pair (FSAL) with per-component error control, and cubic
// Hermite dense output on the last step (used to hit report and stop strains exactly).
#pragma once

#include <functional>
#include <vector>

namespace pscreep
{
  class CreepIntegrator
  {
  public:
    /// dydt = f(t, y); may throw (e.g. ConvergenceError of an equilibrium solve).
    using RateFunction = std::function<void(double t, const std::vector<double> &y, std::vector<double> &dydt)>;

    struct Parameters
    {
      double relative_tolerance = 1e-5;
      double absolute_tolerance = 1e-12;  // m: floor of the error scale where Delta u ~ 0
      double initial_step = 0.;           // s; 0: chosen from the initial rates
      double max_step = 1e30;             // s
      unsigned int max_rejections_in_a_row = 50;
      /// Norm of the scaled local error over the components: the largest (`max`, every
      /// component within its tolerance) or the root mean square (`rms`, as in CVODE and
      /// Hairer's codes: one component whose rate jumps at an event does not reject the step).
      enum class Norm
      {
        max,
        rms
      } error_norm = Norm::max;
    };

    CreepIntegrator(RateFunction f, const Parameters &settings);

    void initialize(double t0, const std::vector<double> &y0);
    /// Advances by one accepted step (rejecting and retrying as needed). Optionally caps the
    /// step so that it ends at `t_limit`.
    void step(double t_limit = 1e300);

    double time() const { return t_; }
    double previous_time() const { return t_prev_; }
    const std::vector<double> &state() const { return y_; }
    const std::vector<double> &rate() const { return f_; }
    /// Cubic Hermite interpolation on [previous_time(), time()].
    std::vector<double> interpolate(double t) const;
    double next_step_size() const { return h_; }
    unsigned long accepted_steps() const { return accepted_; }
    unsigned long rejected_steps() const { return rejected_; }
    unsigned long rate_evaluations() const { return evaluations_; }

    /// Restores a state saved by a checkpoint (time, state, rate, next step size, counters).
    void restore(double t, const std::vector<double> &y, const std::vector<double> &f, double h, unsigned long accepted,
                 unsigned long rejected);

  private:
    RateFunction f_fn_;
    Parameters s_;
    double t_ = 0., t_prev_ = 0., h_ = 0.;
    std::vector<double> y_, f_, y_prev_, f_prev_;
    unsigned long accepted_ = 0, rejected_ = 0, evaluations_ = 0;
    void eval(double t, const std::vector<double> &y, std::vector<double> &dydt);
  };

  /// The time in [t0, t1] where g changes sign (g0 = g(t0), g1 = g(t1) of opposite signs or
  /// zero), by Illinois-modified regula falsi to 1e-13 relative: used with the dense output
  /// to hit report and stop values of a monotone quantity within a step.
  double locate_crossing(const std::function<double(double)> &g, double t0, double g0, double t1, double g1);
}  // namespace pscreep
