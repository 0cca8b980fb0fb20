// Nonlinear least squares for the calibration fits: GSL's trust-region Levenberg-Marquardt
// (gsl_multifit_nlinear), with an analytic Jacobian or GSL's forward differences, and the
// parameter covariance s^2 (J^T J)^-1 with s^2 = sum r_i^2 / (n - p) (docs/calibration.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  struct LeastSquaresProblem
  {
    std::size_t n_residuals = 0;
    /// f(x): n_residuals residuals at the p parameters x.
    std::function<void(const std::vector<double> &x, std::vector<double> &f)> residuals;
    /// J(x), row-major n x p; empty: forward differences (the residuals must be smooth in x).
    std::function<void(const std::vector<double> &x, std::vector<double> &J)> jacobian;
  };

  struct LeastSquaresResult
  {
    std::vector<double> x, residuals;
    std::vector<double> covariance;  // of x, row-major p x p
    double rms_residual = 0., max_abs_residual = 0., median_abs_residual = 0.;
    unsigned int iterations = 0;
    std::string stop_criterion;
  };

  /// Throws ConvergenceError naming `what` if the iteration fails.
  LeastSquaresResult solve_least_squares(const LeastSquaresProblem &problem, const std::vector<double> &x0,
                                         unsigned int max_iterations, const std::string &what);
}  // namespace pscreep::calibration
