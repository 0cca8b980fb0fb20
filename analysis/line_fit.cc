#include "line_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pscreep::analysis
{
  LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y)
  {
    const std::size_t n = x.size();
    if (n < 2 || y.size() != n) throw std::invalid_argument("a line fit needs two or more points");
    double mx = 0., my = 0.;
    for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
    mx /= n, my /= n;
    double sxx = 0., sxy = 0., syy = 0.;
    for (std::size_t i = 0; i < n; ++i)
      {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
      }
    if (!(sxx > 0.)) throw std::invalid_argument("a line fit needs two or more distinct x values");
    LineFit f;
    f.points = n;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    double ssr = 0.;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double r = y[i] - f.intercept - f.slope * x[i];
        ssr += r * r;
        f.max_residual = std::max(f.max_residual, std::abs(r));
      }
    f.rms_residual = std::sqrt(ssr / n);
    f.r_squared = syy > 0. ? 1. - ssr / syy : 1.;
    f.slope_standard_error = n > 2 ? std::sqrt(ssr / (n - 2) / sxx) : 0.;
    return f;
  }
}  // namespace pscreep::analysis
