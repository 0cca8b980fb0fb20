// Ordinary least squares of y = intercept + slope x, with the standard error of the slope and
// the goodness of fit (coefficient of determination R^2, rms and max residual).
#pragma once

#include <cstddef>
#include <vector>

namespace pscreep::analysis
{
  struct LineFit
  {
    double slope = 0., intercept = 0.;
    double slope_standard_error = 0.;  // from the residuals; 0 for two points (undefined, see `points`)
    double r_squared = 0.;
    double rms_residual = 0., max_residual = 0.;
    std::size_t points = 0;
  };

  /// Throws std::invalid_argument for fewer than two points or no spread in x.
  LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y);
}  // namespace pscreep::analysis
