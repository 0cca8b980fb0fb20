// The time-step controller of the contact evolution. Three things bound a backward-Euler step:
//   - the largest local increment of the dissolved thickness (proportional to dt),
//   - the local error estimate dt/2 |J^{n+1} - J^n| s / rho_s (proportional to dt^2),
//   - the contraction factor of the elasticity-film fixed point (proportional to dt: the
//     iteration w <- w^n + dt s J(w) / rho_s diverges beyond a step of the order of the
//     relaxation time of the contact). In the default runs this is the bound that matters.
// Each is measured on every attempt as a ratio to its target. The next step follows from the
// ratios: deadbeat for the increment, Gustafsson's PI formula for the error (its history damps
// the oscillations of accept/reject cycles), a growth limit, and no growth right after a
// rejection. The contraction factor rho is about C dt, but C jumps with the active set: a step
// during which no node enters the contact measures a C several times smaller than the next
// one. The bound therefore uses the largest C of the last few attempts (rejected ones
// included). A rejected step is retried at the step the measured ratios predict, not at a fixed
// fraction.
#pragma once

#include <array>
#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    /// What one attempted step measured.
    struct StepMeasurement
    {
      bool converged = false;       // the fixed point converged (and no solver failed)
      bool diverging = false;       // the fixed point was stopped because it diverged
      double increment_ratio = 0.;  // largest increment / (Maximum increment a^2/R)
      double error_ratio = 0.;      // local error / (Error tolerance a^2/R)
      double contraction = 0.;      // measured contraction factor of the fixed point (0: unknown)
    };

    class StepController
    {
    public:
      /// Accepted if converged, the increment within 1.5 x its bound and the error within its tolerance.
      static bool acceptable(const StepMeasurement &m);

      /// The step after an accepted step of size `step`, at most max_growth x growth_base (the
      /// step before it was shortened to hit an output time; `step` otherwise), and at most
      /// growth_base right after a rejection.
      double after_accept(double step, double growth_base, const StepMeasurement &m);
      /// The step to retry after a rejected step of size `step`.
      double after_reject(double step, const StepMeasurement &m);

      /// The history (for checkpoints: a resumed run takes the same steps).
      std::vector<double> state() const;
      void set_state(const std::vector<double> &s);
      static constexpr unsigned int stiffness_memory = 8;  // attempts over which the largest C is taken
      static constexpr unsigned int state_size = 3 + stiffness_memory;

      static constexpr double safety = 0.9;              // target fraction of each bound
      static constexpr double target_contraction = 0.4;  // of the fixed point: fewest evaluations per unit time
      static constexpr double max_growth = 2.;
      static constexpr double min_factor = 0.1, max_reject_factor = 0.7;

    private:
      double previous_error_ratio = 0.;  // of the last accepted step (0: none)
      bool rejected_last = false;
      std::array<double, stiffness_memory> stiffness{};  // C = rho / dt of the last attempts, 1/s (ring)
      unsigned int next_stiffness = 0;

      void remember_stiffness(double step, const StepMeasurement &m);
      /// The factor that brings the increment and the contraction to their targets.
      double linear_bounds_factor(double step, const StepMeasurement &m) const;
    };
  }  // namespace contact_fem
}  // namespace pscreep
