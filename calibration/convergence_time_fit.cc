#include "convergence_time_fit.h"

#include "../common/input_error.h"

#include <cmath>

namespace pscreep
{
  ConvergenceTimes convergence_times(const CalibrationCase &c, const ContactRunSeries &fem, const Material &material,
                                     unsigned int n_levels, bool logarithmic, const NormalContactLaw &contact_law)
  {
    const std::vector<double> conv = fem.convergence();
    const double end = conv.back();
    if (!(end > 0.) || n_levels < 2)
      throw InputError("case " + c.id() + ": the FEM's centre convergence does not grow; nothing to fit");
    ConvergenceTimes d{ConvergencePath(c.conditions, material, end, contact_law), {}, {}};
    for (unsigned int j = 0; j < n_levels; ++j)
      {
        const double x = j / (n_levels - 1.);
        const double level = end * (logarithmic ? std::pow(10., -2. * (1. - x)) : 0.01 + 0.99 * x);
        const double t = time_to_reach(fem.time, conv, level);
        if (!(t > 0.)) continue;  // reached at t = 0: no information on the rate
        d.levels.push_back(level);
        d.fem_times.push_back(t);
      }
    return d;
  }

  Eq7FitResult fit_eq7_to_convergence_times(const std::vector<ConvergenceTimes> &data,
                                            const Eq7FitSettings &settings)
  {
    const bool with_q = settings.fit_transition_exponent;
    std::size_t n = 0;
    for (const ConvergenceTimes &d : data) n += d.levels.size();
    const std::size_t p = with_q ? 3 : 2;
    if (n <= p)
      throw InputError("eq. 7 trajectory fit: " + std::to_string(n) + " convergence levels for " +
                       std::to_string(p) + " coefficients; add cases or samples per case");

    LeastSquaresProblem problem;
    problem.n_residuals = n;
    problem.residuals = [&](const std::vector<double> &x, std::vector<double> &f) {
      const Eq7RateLaw law(std::exp(x[0]), std::exp(x[1]), Eq7RateLaw::default_multiplier_F,
                           with_q ? std::exp(x[2]) : 1.);
      std::size_t i = 0;
      for (const ConvergenceTimes &d : data)
        {
          const std::vector<double> t = d.path.times_to_convergence(law, d.levels);
          for (std::size_t j = 0; j < t.size(); ++j) f[i++] = std::log(t[j] / d.fem_times[j]);
        }
    };
    LeastSquaresResult solution = solve_least_squares(problem, eq7_fit_start(settings), settings.max_iterations,
                                                      "eq. 7 least squares on the convergence times");
    Eq7FitResult r = eq7_fit_result(solution);
    r.residual_quantity = "ln time to convergence level";
    return r;
  }
}  // namespace pscreep
