#include "classic_law_test.h"

#include "line_fit.h"

#include "../common/input_error.h"

#include <cmath>

namespace pscreep::analysis
{
  namespace
  {
    ClassicFit to_classic(const LineFit &f, double residual_scale)
    {
      ClassicFit c;
      c.available = true;
      c.slope = f.slope;
      c.intercept = f.intercept;
      c.r_squared = f.r_squared;
      c.rms_residual = f.rms_residual / residual_scale;
      return c;
    }

    nlohmann::json fit_json(const ClassicFit &f, const std::string &slope_unit, const std::string &intercept_unit,
                            const std::string &residual)
    {
      if (!f.available) return {{"available", false}, {"note", f.note}};
      return {{"available", true},
              {"slope", f.slope},
              {"slope_unit", slope_unit},
              {"intercept", f.intercept},
              {"intercept_unit", intercept_unit},
              {"r_squared", f.r_squared},
              {"rms_residual", f.rms_residual},
              {"residual", residual}};
    }
  }  // namespace

  nlohmann::json ClassicLawTest::to_json() const
  {
    return {{"log_rate_vs_porosity", fit_json(log_rate_vs_porosity, "1", "ln(1/s)", "ln rate")},
            {"inverse_rate_vs_time", fit_json(inverse_rate_vs_time, "1", "s", "relative to the mean of 1/rate")}};
  }

  ClassicLawTest test_classic_law(const SmoothCreepCurve &curve, const ClassicLawParameters &s)
  {
    ClassicLawTest test;
    double t0 = curve.time_at_strain(s.from_strain);
    if (t0 <= 0.) t0 = curve.first_time();
    const double t1 = curve.last_time();
    if (curve.time_at_strain(s.from_strain) < 0. || !(t1 > t0) || s.points < 3)
      {
        const std::string why = "the run does not go past strain " + format_number(s.from_strain);
        test.log_rate_vs_porosity.note = test.inverse_rate_vs_time.note = why;
        return test;
      }
    std::vector<double> t, phi, log_rate, inverse_rate;
    for (unsigned int i = 0; i < s.points; ++i)
      {
        const double ti = t0 + (t1 - t0) * i / (s.points - 1.);
        const double rate = curve.strain_rate(ti);
        if (!(rate > 0.))
          {
            test.log_rate_vs_porosity.note = test.inverse_rate_vs_time.note =
              "the smoothed strain rate is not positive at t = " + format_number(ti) + " s";
            return test;
          }
        t.push_back(ti);
        log_rate.push_back(std::log(rate));
        inverse_rate.push_back(1. / rate);
        if (curve.has_porosity()) phi.push_back(curve.porosity(ti));
      }
    double mean_inverse = 0.;
    for (double v : inverse_rate) mean_inverse += v / inverse_rate.size();
    test.inverse_rate_vs_time = to_classic(fit_line(t, inverse_rate), mean_inverse);
    if (curve.has_porosity()) test.log_rate_vs_porosity = to_classic(fit_line(phi, log_rate), 1.);
    else test.log_rate_vs_porosity.note = "not available: the run records no porosity (1-D chain)";
    return test;
  }
}  // namespace pscreep::analysis
