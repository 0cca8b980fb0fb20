#include "creep_integrator.h"

#include "input_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pscreep
{
  CreepIntegrator::CreepIntegrator(RateFunction f, const Parameters &settings) : f_fn_(std::move(f)), s_(settings)
  {
    require_positive("Relative tolerance", s_.relative_tolerance, "");
    require_positive("Absolute tolerance", s_.absolute_tolerance, "m");
  }

  void CreepIntegrator::eval(double t, const std::vector<double> &y, std::vector<double> &dydt)
  {
    dydt.resize(y.size());
    f_fn_(t, y, dydt);
    ++evaluations_;
  }

  void CreepIntegrator::initialize(double t0, const std::vector<double> &y0)
  {
    t_ = t_prev_ = t0;
    y_ = y_prev_ = y0;
    eval(t_, y_, f_);
    f_prev_ = f_;
    if (s_.initial_step > 0.) h_ = s_.initial_step;
    else
      {
        // A step that changes each Delta u by about the absolute tolerance: the error control
        // then grows it by at most 5x per step.
        double max_rate = 0.;
        for (double r : f_) max_rate = std::max(max_rate, std::abs(r));
        h_ = max_rate > 0. ? s_.absolute_tolerance / max_rate : 1.;
      }
    h_ = std::min(h_, s_.max_step);
  }

  void CreepIntegrator::restore(double t, const std::vector<double> &y, const std::vector<double> &f, double h,
                                unsigned long accepted, unsigned long rejected)
  {
    t_ = t_prev_ = t;
    y_ = y_prev_ = y;
    f_ = f_prev_ = f;
    h_ = h;
    accepted_ = accepted;
    rejected_ = rejected;
  }

  namespace
  {
    /// The stages k2, k3 and the 3rd-order solution y3 (with k4 = f(t_end, y3), first same as
    /// last) of the Bogacki-Shampine 3(2) pair from (t, y, k1 = f) with step h to t_end.
    template <class Eval>
    void bogacki_shampine_stages(const Eval &eval, double t, const std::vector<double> &y, const std::vector<double> &f,
                                 double h, double t_end, std::vector<double> &k2, std::vector<double> &k3,
                                 std::vector<double> &k4, std::vector<double> &ytmp, std::vector<double> &y3)
    {
      const std::size_t n = y.size();
      for (std::size_t i = 0; i < n; ++i) ytmp[i] = y[i] + 0.5 * h * f[i];
      eval(t + 0.5 * h, ytmp, k2);
      for (std::size_t i = 0; i < n; ++i) ytmp[i] = y[i] + 0.75 * h * k2[i];
      eval(t + 0.75 * h, ytmp, k3);
      for (std::size_t i = 0; i < n; ++i) y3[i] = y[i] + h * (2. / 9. * f[i] + 1. / 3. * k2[i] + 4. / 9. * k3[i]);
      eval(t_end, y3, k4);
    }

    /// The scaled local error y3 - y2 in the chosen norm, with the embedded 2nd-order solution
    /// y2 = y + h (7/24 k1 + 1/4 k2 + 1/3 k3 + 1/8 k4).
    double scaled_error(const CreepIntegrator::Parameters &s, double h, const std::vector<double> &y,
                        const std::vector<double> &f, const std::vector<double> &k2, const std::vector<double> &k3,
                        const std::vector<double> &k4, const std::vector<double> &y3)
    {
      const std::size_t n = y.size();
      double err = 0.;
      for (std::size_t i = 0; i < n; ++i)
        {
          const double e = h * (-5. / 72. * f[i] + 1. / 12. * k2[i] + 1. / 9. * k3[i] - 1. / 8. * k4[i]);
          const double scale = s.absolute_tolerance + s.relative_tolerance * std::max(std::abs(y[i]), std::abs(y3[i]));
          const double r = std::abs(e) / scale;
          err = s.error_norm == CreepIntegrator::Parameters::Norm::max ? std::max(err, r) : err + r * r;
        }
      if (s.error_norm == CreepIntegrator::Parameters::Norm::rms && n > 0) err = std::sqrt(err / n);
      return err;
    }

    /// The factor of a rejected step. Two error rejections in a row tell how the error really
    /// scales with h: near an event (the pack rearranges, a contact opens) it falls far more
    /// slowly than h^3, and the h^3 model would reject again and again.
    double rejection_factor(double factor, double err, double h, double rejected_err, double rejected_h)
    {
      double shrink = factor;
      if (rejected_h > h && err < rejected_err)
        {
          const double order = std::clamp(std::log(rejected_err / err) / std::log(rejected_h / h), 0.5, 3.);
          shrink = 0.9 * std::pow(err, -1. / order);
        }
      return std::clamp(shrink, 0.1, 0.9);
    }
  }  // namespace

  void CreepIntegrator::step(double t_limit)
  {
    const std::size_t n = y_.size();
    std::vector<double> k2(n), k3(n), k4(n), ytmp(n), y3(n);
    double rejected_err = 0., rejected_h = 0.;  // the last error rejection of this step
    const auto eval = [this](double t, const std::vector<double> &y, std::vector<double> &dydt) {
      this->eval(t, y, dydt);
    };
    for (unsigned int attempt = 0;; ++attempt)
      {
        if (attempt >= s_.max_rejections_in_a_row)
          {
            std::ostringstream m;
            m << "creep time step rejected " << attempt << " times in a row at t = " << t_ << " s (step " << h_
              << " s); loosen 'Relative tolerance' or check the material data";
            throw ConvergenceError(m.str());
          }
        const double h = std::min(h_, t_limit - t_);
        if (!(h > 0.) || t_ + h == t_)
          throw ConvergenceError("creep time step underflow at t = " + std::to_string(t_) + " s");
        const double t_end = (h == t_limit - t_) ? t_limit : t_ + h;
        try
          {
            bogacki_shampine_stages(eval, t_, y_, f_, h, t_end, k2, k3, k4, ytmp, y3);
          }
        catch (const ConvergenceError &)
          {
            // A stage whose equilibrium failed: reject the step and retry with a quarter of it
            // (the rejection limit above still ends a run that cannot proceed).
            ++rejected_;
            h_ = 0.25 * h;
            continue;
          }
        const double err = scaled_error(s_, h, y_, f_, k2, k3, k4, y3);
        const double factor = err > 0. ? 0.9 * std::pow(err, -1. / 3.) : 5.;
        if (err <= 1.)
          {
            t_prev_ = t_;
            y_prev_ = y_;
            f_prev_ = f_;
            t_ = t_end;
            y_ = y3;
            f_ = k4;
            ++accepted_;
            // Keep the unconstrained step size when only the limit shortened this one. No
            // growth right after a rejection (Hairer, Norsett and Wanner, II.4): the error
            // estimate just proved optimistic.
            const double grown = h * std::clamp(factor, 0.2, attempt > 0 ? 1. : 5.);
            h_ = std::min(h < h_ ? std::max(h_, grown) : grown, s_.max_step);
            return;
          }
        ++rejected_;
        h_ = h * rejection_factor(factor, err, h, rejected_err, rejected_h);
        rejected_err = err;
        rejected_h = h;
      }
  }

  std::vector<double> CreepIntegrator::interpolate(double t) const
  {
    const double h = t_ - t_prev_;
    std::vector<double> y(y_.size());
    if (h <= 0.) return y_;
    const double s = (t - t_prev_) / h;
    const double h00 = (1. + 2. * s) * (1. - s) * (1. - s), h10 = s * (1. - s) * (1. - s);
    const double h01 = s * s * (3. - 2. * s), h11 = s * s * (s - 1.);
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] = h00 * y_prev_[i] + h10 * h * f_prev_[i] + h01 * y_[i] + h11 * h * f_[i];
    return y;
  }

  double locate_crossing(const std::function<double(double)> &g, double a, double fa, double b, double fb)
  {
    if (fa == 0.) return a;
    if (fb == 0.) return b;
    int side = 0;
    for (int it = 0; it < 100 && b - a > 1e-13 * std::abs(b); ++it)
      {
        const double c = (a * fb - b * fa) / (fb - fa);
        const double fc = g(c);
        if (fc == 0.) return c;
        if ((fc > 0.) == (fb > 0.))
          {
            b = c;
            fb = fc;
            if (side == -1) fa *= 0.5;
            side = -1;
          }
        else
          {
            a = c;
            fa = fc;
            if (side == +1) fb *= 0.5;
            side = +1;
          }
      }
    return std::abs(fa) < std::abs(fb) ? a : b;
  }
}  // namespace pscreep
