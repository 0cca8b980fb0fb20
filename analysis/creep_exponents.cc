#include "creep_exponents.h"

#include "line_fit.h"

#include "../common/input_error.h"

#include <algorithm>
#include <cmath>

namespace pscreep::analysis
{
  namespace
  {
    nlohmann::json fit_json(const ExponentFit &f)
    {
      if (!f.available) return {{"available", false}, {"note", f.note}};
      return {{"available", true},
              {"value", f.value},
              {"uncertainty", f.uncertainty},
              {"window_time_begin_s", f.time_begin},
              {"window_time_end_s", f.time_end},
              {"points", f.points}};
    }

    /// Minus-or-plus slope of y(x) with the rule's uncertainty (standard error vs half-window spread).
    ExponentFit slope_fit(const std::vector<double> &x, const std::vector<double> &y, double sign)
    {
      ExponentFit f;
      const LineFit all = fit_line(x, y);
      const std::size_t h = x.size() / 2;
      const LineFit first = fit_line({x.begin(), x.begin() + h + 1}, {y.begin(), y.begin() + h + 1});
      const LineFit second = fit_line({x.begin() + h, x.end()}, {y.begin() + h, y.end()});
      f.available = true;
      f.value = sign * all.slope;
      f.intercept = all.intercept;
      f.uncertainty = std::max(all.slope_standard_error, 0.5 * std::abs(first.slope - second.slope));
      f.points = x.size();
      return f;
    }

    WindowExponents fit_window(const SmoothCreepCurve &curve, double t0, double t1, unsigned int per_decade)
    {
      WindowExponents w;
      const double decades = std::log10(t1 / t0);
      const std::size_t n = static_cast<std::size_t>(std::floor(decades * per_decade)) + 1;
      if (!(t1 > t0) || n < 5)
        {
          for (ExponentFit *f : {&w.xi, &w.a, &w.b})
            f->note = "window shorter than 0.2 decade (" + std::to_string(t0) + " s to " + std::to_string(t1) + " s)";
          return w;
        }
      std::vector<double> lt(n), le(n), lr(n);
      for (std::size_t i = 0; i < n; ++i)
        {
          const double t = t0 * std::pow(t1 / t0, i / (n - 1.));
          lt[i] = std::log(t);
          le[i] = std::log(curve.strain(t));
          const double rate = curve.strain_rate(t);
          lr[i] = rate > 0. ? std::log(rate) : std::nan("");
        }
      w.xi = slope_fit(lt, le, 1.);
      if (std::any_of(lr.begin(), lr.end(), [](double v) { return !std::isfinite(v); }))
        w.a.note = w.b.note = "the smoothed strain rate is not positive in the window";
      else
        {
          w.a = slope_fit(lt, lr, -1.);
          w.b = slope_fit(le, lr, -1.);
        }
      for (ExponentFit *f : {&w.xi, &w.a, &w.b})
        if (f->available) f->time_begin = t0, f->time_end = t1;
      if (w.a.available)
        {
          const double xi = w.xi.value, ux = w.xi.uncertainty;
          w.a_check = w.a.value - (1. - xi);
          w.a_check_uncertainty = std::hypot(w.a.uncertainty, ux);
          w.b_check = w.b.value - (1. - xi) / xi;
          w.b_check_uncertainty = std::hypot(w.b.uncertainty, ux / (xi * xi));
        }
      return w;
    }

    WindowExponents not_available(const std::string &why);

    /// The late window moved to [crossover_factor t_x, t_end], t_x where the early and the
    /// last-decades late power laws meet.
    void refit_after_crossover(const SmoothCreepCurve &curve, const ExponentWindowParameters &s, CreepExponents &e)
    {
      if (!e.early.xi.available || !e.late.xi.available || !(e.early.xi.value > e.late.xi.value))
        {
          e.late = not_available("no early-late crossover (an early and a late window whose xi decreases)");
          return;
        }
      e.crossover_time = std::exp((e.late.xi.intercept - e.early.xi.intercept) / (e.early.xi.value - e.late.xi.value));
      const double t_end = curve.last_time();
      const double begin = std::max(curve.first_time(), s.crossover_factor * e.crossover_time);
      e.late =
        begin < t_end
          ? fit_window(curve, begin, t_end, s.points_per_decade)
          : not_available("the run ends before " + format_number(s.crossover_factor) + " times the crossover time");
    }

    WindowExponents not_available(const std::string &why)
    {
      WindowExponents w;
      for (ExponentFit *f : {&w.xi, &w.a, &w.b}) f->note = why;
      return w;
    }
  }  // namespace

  nlohmann::json WindowExponents::to_json() const
  {
    nlohmann::json j = {{"xi", fit_json(xi)}, {"a", fit_json(a)}, {"b", fit_json(b)}};
    if (a.available)
      j["checks"] = {{"a_minus_1_minus_xi", a_check},
                     {"a_minus_1_minus_xi_uncertainty", a_check_uncertainty},
                     {"b_minus_1_minus_xi_over_xi", b_check},
                     {"b_minus_1_minus_xi_over_xi_uncertainty", b_check_uncertainty}};
    return j;
  }

  nlohmann::json CreepExponents::to_json() const
  {
    nlohmann::json j = {{"early", early.to_json()}, {"late", late.to_json()}};
    if (std::isfinite(crossover_time)) j["crossover_time_s"] = crossover_time;
    return j;
  }

  CreepExponents fit_creep_exponents(const SmoothCreepCurve &curve, const ExponentWindowParameters &s)
  {
    CreepExponents e;
    const double t_end = curve.last_time();
    const double t_late = std::max(curve.first_time(), t_end * std::pow(10., -s.late_decades));
    e.late = fit_window(curve, t_late, t_end, s.points_per_decade);

    double t0 = curve.time_at_strain(s.early_strain_begin);
    if (t0 <= 0.) t0 = curve.first_time();  // the run starts above the early strain
    const double t1 = curve.time_at_strain(s.early_strain_end);
    if (t1 < 0.)
      e.early = not_available("the run does not reach the end strain of the early window (" +
                              format_number(s.early_strain_end) + ")");
    else e.early = fit_window(curve, t0, t1, s.points_per_decade);
    if (s.late_window == ExponentWindowParameters::LateWindow::after_crossover) refit_after_crossover(curve, s, e);
    return e;
  }
}  // namespace pscreep::analysis
