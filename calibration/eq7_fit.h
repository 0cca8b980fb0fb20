// Least-squares fit of the eq. 7 coefficients to the instantaneous dissolution rates of the
// contact FEM (`Calibration/Fit objective = dissolution rate`; the default objective, the
// time to reach each centre convergence, is calibration/convergence_time_fit.h).
//
// Unknowns: theta = (ln alpha, ln beta[, ln q]) (positivity for free); residuals in log space,
//   r_i = ln(rate_eq7(theta; N_i, a_i, kinetics_i)) - ln(rate_i),
// so every sample weighs as a relative error. GSL's trust-region Levenberg-Marquardt
// (gsl_multifit_nlinear) with the analytic Jacobian; standard errors from the covariance
// s^2 (J^T J)^-1 with s^2 = sum r_i^2 / (n - p) (see docs/calibration.md).
#pragma once

#include "least_squares.h"

#include "../common/material.h"
#include "../laws/eq7_rate_law.h"

#include <memory>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  struct RateSample
  {
    ContactKinetics kinetics;
    double force;   // N, N
    double radius;  // stressed contact radius a, m
    double rate;    // d(Delta u)/dt of the FEM, m/s (> 0)
    double multiplier_F = laws::Eq7RateLaw::default_multiplier_F;
  };

  struct Eq7FitParameters
  {
    /// What the fit matches: the FEM's time to reach each level of centre convergence along
    /// the aggregate's one-contact model, or its instantaneous d(Delta u)/dt at its own a.
    enum class Objective
    {
      convergence_time,
      dissolution_rate
    } objective = Objective::convergence_time;
    /// Convergence levels from 1 % of a case's final convergence to the final one: uniform in
    /// ln c (every factor of growth weighs the same) or in c (the mature contact dominates).
    bool logarithmic_levels = false;
    bool fit_transition_exponent = false;
    /// Objective convergence time only: also fit the flat fraction phi of the effective flat
    /// geometry (laws/effective_flat_geometry.h), from flat_fraction_start.
    bool fit_flat_fraction = false;
    double flat_fraction_start = 1.;
    // The fit starts from the default coefficients.
    double alpha_start = laws::Eq7RateLaw::default_alpha, beta_start = laws::Eq7RateLaw::default_beta,
           transition_exponent_start = laws::Eq7RateLaw::default_transition_exponent;
    /// Objective convergence time: the form fitted, its coefficients() the unknowns (from their
    /// values here), with Transition exponent if fit_transition_exponent; null: eq. 7 from
    /// alpha_start, beta_start (and transition_exponent_start).
    std::shared_ptr<const RateLaw> law;
    unsigned int max_iterations = 500;
  };

  struct Eq7FitResult
  {
    double alpha = laws::Eq7RateLaw::default_alpha, beta = laws::Eq7RateLaw::default_beta,
           transition_exponent = laws::Eq7RateLaw::default_transition_exponent;
    /// Standard errors (delta method from the log-parameter covariance), same units.
    double alpha_error = 0., beta_error = 0., transition_exponent_error = 0.;
    /// Covariance of (ln alpha, ln beta[, ln q]), row-major p x p.
    std::vector<double> log_covariance;
    unsigned int n_parameters = 2;
    std::vector<double> residuals;  // ln(eq7) - ln(FEM) of `residual_quantity`, per sample
    std::string residual_quantity = "ln rate";
    double rms_residual = 0., max_abs_residual = 0., median_abs_residual = 0.;
    unsigned int iterations = 0;
    std::string stop_criterion;
    /// The fitted flat fraction phi of the effective flat and its standard error (0: not fitted).
    double flat_fraction = 0., flat_fraction_error = 0.;
    /// Objective convergence time: the fitted coefficients (entry, value) and their standard
    /// errors in the order of the unknowns, and the fitted law (alpha, beta, q above are its
    /// Alpha, Beta and Transition exponent).
    PluginParameterValues coefficients, coefficient_errors;
    /// Coefficients the data do not determine: the standard error of their ln exceeds 1 (a
    /// factor e either way) or is not finite. The fit is then not meaningful (a warning).
    std::vector<std::string> undetermined;
    std::shared_ptr<const RateLaw> law;
  };

  /// Throws InputError for unusable data (fewer samples than parameters, rates <= 0) and
  /// ConvergenceError if the least-squares iteration fails.
  Eq7FitResult fit_eq7(const std::vector<RateSample> &samples, const Eq7FitParameters &settings);

  /// Starting point (ln alpha, ln beta[, ln q]) of a fit.
  std::vector<double> eq7_fit_start(const Eq7FitParameters &settings);
  /// The coefficients and their standard errors (delta method) from a least-squares solution
  /// in (ln alpha, ln beta[, ln q]).
  Eq7FitResult eq7_fit_result(const LeastSquaresResult &solution);
}  // namespace pscreep::calibration
