#include "late_prefactor.h"

#include "line_fit.h"

#include <algorithm>
#include <cmath>

namespace pscreep::analysis
{
  namespace
  {
    /// (ln t, ln eps) of the smoothed curve at log-uniform times of the window [t0, t1].
    void sample_window(const SmoothCreepCurve &curve, double t0, double t1, unsigned int per_decade,
                       std::vector<double> &ln_t, std::vector<double> &ln_eps)
    {
      // Rounded so that a window of exactly one decade has per_decade + 1 points whatever the
      // rounding of t1 / t0 (the shared xi weighs the runs by their points).
      const std::size_t n = static_cast<std::size_t>(std::floor(std::log10(t1 / t0) * per_decade + 1e-6)) + 1;
      for (std::size_t i = 0; i < n; ++i)
        {
          const double t = t0 * std::pow(t1 / t0, i / (n - 1.));
          ln_t.push_back(std::log(t));
          ln_eps.push_back(std::log(curve.strain(t)));
        }
    }

    double mean(const std::vector<double> &v)
    {
      double s = 0.;
      for (double x : v) s += x;
      return s / v.size();
    }
  }  // namespace

  LatePrefactorFit fit_late_prefactor(const ApparentFamily &family, const std::vector<AnalysedRun> &runs,
                                      const std::vector<CreepExponents> &exponents, unsigned int points_per_decade)
  {
    LatePrefactorFit f;
    std::vector<std::vector<double>> ln_t, ln_eps;
    std::vector<double> variable;
    for (std::size_t i : family.members)
      {
        const ExponentFit &late = exponents[i].late.xi;
        if (!late.available) continue;  // its late window is too short
        ln_t.emplace_back();
        ln_eps.emplace_back();
        sample_window(runs[i].curve, late.time_begin, late.time_end, points_per_decade, ln_t.back(), ln_eps.back());
        variable.push_back(family_variable(family.quantity, runs[i].run.conditions));
      }
    const auto [lowest, highest] = std::minmax_element(variable.begin(), variable.end());
    if (variable.size() < 2 || !(*highest > *lowest))
      {
        f.note = "not available: fewer than two runs of the family with different conditions have a late window";
        return f;
      }
    // One slope for every run, an intercept each: the within-run least squares.
    double sxy = 0., sxx = 0.;
    std::vector<double> mt, me;
    for (std::size_t j = 0; j < variable.size(); ++j)
      {
        mt.push_back(mean(ln_t[j]));
        me.push_back(mean(ln_eps[j]));
        for (std::size_t k = 0; k < ln_t[j].size(); ++k)
          {
            sxy += (ln_t[j][k] - mt[j]) * (ln_eps[j][k] - me[j]);
            sxx += (ln_t[j][k] - mt[j]) * (ln_t[j][k] - mt[j]);
          }
      }
    f.shared_xi = sxy / sxx;
    for (std::size_t j = 0; j < variable.size(); ++j) f.ln_prefactor.push_back(me[j] - f.shared_xi * mt[j]);
    const LineFit line = fit_line(variable, f.ln_prefactor);
    // The same slope with each run's own xi, t in units of the family's mean window centre
    // (unit-free too): it differs from the shared-xi slope as far as the curves are not parallel.
    double centre = 0.;
    for (double m : mt) centre += m / mt.size();
    std::vector<double> own;
    for (std::size_t j = 0; j < variable.size(); ++j)
      {
        double jxy = 0., jxx = 0.;
        for (std::size_t k = 0; k < ln_t[j].size(); ++k)
          {
            jxy += (ln_t[j][k] - mt[j]) * (ln_eps[j][k] - me[j]);
            jxx += (ln_t[j][k] - mt[j]) * (ln_t[j][k] - mt[j]);
          }
        own.push_back(me[j] - jxy / jxx * (mt[j] - centre));
      }
    const double scale = std::abs(slope_factor(family.quantity));
    f.available = true;
    f.value = slope_factor(family.quantity) * line.slope;
    f.nonparallel = scale * std::abs(fit_line(variable, own).slope - line.slope);
    f.uncertainty = line.points > 2 ? std::max(scale * line.slope_standard_error, f.nonparallel) : -1.;
    f.r_squared = line.r_squared;
    return f;
  }
}  // namespace pscreep::analysis
