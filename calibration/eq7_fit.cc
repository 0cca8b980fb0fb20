#include "eq7_fit.h"

#include "../common/input_error.h"
#include "../laws/eq7_rate_law.h"

#include <cmath>

namespace pscreep::calibration
{
  namespace
  {
    // ln(rate) = ln(F X) - ln R_total, with ln R_total = ln R_d + (1/q) ln(1 + t),
    // t = (R_f/R_d)^q, R_d = alpha/K_s, R_f = beta rho_s a^2/(rho_f Z).
    void model(const RateSample &s, double ln_alpha, double ln_beta, double q, double &ln_rate, double d[3])
    {
      const ContactKinetics &k = s.kinetics;
      const double X = k.stress_to_driving_force() * s.force / (pi * s.radius * s.radius);
      const double ln_Rd = ln_alpha - std::log(k.dissolution_rate_Ks);
      const double ln_Rf =
        ln_beta + std::log(k.solid_density * s.radius * s.radius / (k.fluid_density * k.interface_diffusivity_Z));
      const double ln_rho = ln_Rf - ln_Rd;
      // ln(1 + t) and t/(1 + t) without overflow for large q ln rho
      const double x = q * ln_rho;
      const double log1pt = x > 0. ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
      const double w = x > 0. ? 1. / (1. + std::exp(-x)) : std::exp(x) / (1. + std::exp(x));  // t/(1+t)
      ln_rate = std::log(s.multiplier_F * X) - ln_Rd - log1pt / q;
      d[0] = -(1. - w);                    // d ln_rate / d ln alpha
      d[1] = -w;                           // d ln_rate / d ln beta
      d[2] = -(-log1pt / q + w * ln_rho);  // d ln_rate / d ln q
    }
  }  // namespace

  Eq7FitResult fit_eq7(const std::vector<RateSample> &samples, const Eq7FitParameters &settings)
  {
    const std::size_t p = settings.fit_transition_exponent ? 3 : 2, n = samples.size();
    if (n <= p)
      throw InputError("eq. 7 fit: " + std::to_string(n) + " samples for " + std::to_string(p) +
                       " coefficients; add cases or samples per case");
    for (const RateSample &s : samples)
      if (!(s.rate > 0.) || !(s.radius > 0.) || !(s.force > 0.))
        throw InputError("eq. 7 fit: a sample has a non-positive rate, radius or force");

    LeastSquaresProblem problem;
    problem.n_residuals = n;
    // The model at every sample: ln rate and its derivatives, handed to `use(i, ln_rate, d)`.
    auto for_each_sample = [&](const std::vector<double> &x, auto use) {
      const double q = p == 3 ? std::exp(x[2]) : 1.;
      double d[3];
      for (std::size_t i = 0; i < n; ++i)
        {
          double ln_rate;
          model(samples[i], x[0], x[1], q, ln_rate, d);
          use(i, ln_rate, d);
        }
    };
    problem.residuals = [&](const std::vector<double> &x, std::vector<double> &f) {
      for_each_sample(
        x, [&](std::size_t i, double ln_rate, const double *) { f[i] = ln_rate - std::log(samples[i].rate); });
    };
    problem.jacobian = [&](const std::vector<double> &x, std::vector<double> &J) {
      for_each_sample(x, [&](std::size_t i, double, const double *d) {
        for (std::size_t j = 0; j < p; ++j) J[i * p + j] = d[j];
      });
    };
    const LeastSquaresResult solution =
      solve_least_squares(problem, eq7_fit_start(settings), settings.max_iterations,
                          "eq. 7 least squares (check the FEM rates, or fit without the transition exponent)");
    return eq7_fit_result(solution);
  }

  std::vector<double> eq7_fit_start(const Eq7FitParameters &settings)
  {
    std::vector<double> x0{std::log(settings.alpha_start), std::log(settings.beta_start)};
    if (settings.fit_transition_exponent) x0.push_back(std::log(settings.transition_exponent_start));
    return x0;
  }

  Eq7FitResult eq7_fit_result(const LeastSquaresResult &solution)
  {
    const std::size_t p = solution.x.size();
    Eq7FitResult r;
    r.n_parameters = p;
    r.iterations = solution.iterations;
    r.stop_criterion = solution.stop_criterion;
    r.alpha = std::exp(solution.x[0]);
    r.beta = std::exp(solution.x[1]);
    if (p == 3) r.transition_exponent = std::exp(solution.x[2]);
    r.residuals = solution.residuals;
    r.rms_residual = solution.rms_residual;
    r.max_abs_residual = solution.max_abs_residual;
    r.median_abs_residual = solution.median_abs_residual;
    r.log_covariance = solution.covariance;
    r.alpha_error = r.alpha * std::sqrt(r.log_covariance[0]);
    r.beta_error = r.beta * std::sqrt(r.log_covariance[p + 1]);
    if (p == 3) r.transition_exponent_error = r.transition_exponent * std::sqrt(r.log_covariance[8]);
    return r;
  }
}  // namespace pscreep::calibration
