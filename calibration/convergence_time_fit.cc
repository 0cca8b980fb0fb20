#include "convergence_time_fit.h"

#include "../common/input_error.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <tuple>

namespace pscreep::calibration
{
  namespace
  {
    double logistic(double x) { return 1. / (1. + std::exp(-x)); }

    // The cases' paths under their geometry with Flat fraction phi (the effective flat if theirs has
    // none), built again only when phi changes
    // (the forward-difference Jacobian varies one unknown at a time).
    class FlatFractionPaths
    {
    public:
      explicit FlatFractionPaths(const std::vector<ConvergenceTimes> &data) : data_(data) {}
      void set(double phi)
      {
        if (phi == phi_) return;
        phi_ = phi;
        geometry_ = flat_fraction_geometry(*data_.front().geometry, phi);
        paths_.clear();
        for (const ConvergenceTimes &d : data_)
          paths_.emplace_back(d.conditions, d.material, d.convergence_end, *d.contact_law, *geometry_);
      }
      const ConvergencePath &path(std::size_t k) const { return paths_[k]; }

    private:
      const std::vector<ConvergenceTimes> &data_;
      double phi_ = -1.;
      std::shared_ptr<const FlatGeometry> geometry_;
      std::vector<ConvergencePath> paths_;
    };
  }  // namespace

  std::shared_ptr<const FlatGeometry> flat_fraction_geometry(const FlatGeometry &geometry, double phi)
  {
    if (std::isnan(flat_geometry_parameter(geometry, "Flat fraction")))
      return flat_geometry_from_json({{"model", "effective flat"}, {"flat_fraction", phi}}, "flat fraction fit");
    return flat_geometry_with(geometry, "Flat fraction", phi);
  }

  ConvergenceTimes convergence_times(const CalibrationCase &c, const ContactRunSeries &fem, const Material &material,
                                     unsigned int n_levels, bool logarithmic, const NormalContactLaw &contact_law,
                                     const FlatGeometry &geometry)
  {
    const std::vector<double> conv = fem.convergence();
    const double end = conv.back();
    if (!(end > 0.) || n_levels < 2)
      throw InputError("case " + c.id() + ": the FEM's centre convergence does not grow; nothing to fit");
    ConvergenceTimes d{ConvergencePath(c.conditions, material, end, contact_law, geometry),
                       {},
                       {},
                       c.conditions,
                       end,
                       material,
                       &contact_law,
                       &geometry};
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

  Eq7FitResult fit_eq7_to_convergence_times(const std::vector<ConvergenceTimes> &data, const Eq7FitParameters &settings)
  {
    const bool with_q = settings.fit_transition_exponent, with_phi = settings.fit_flat_fraction;
    const std::shared_ptr<const RateLaw> start =
      settings.law ? settings.law
                   : std::make_shared<laws::Eq7RateLaw>(settings.alpha_start, settings.beta_start,
                                                        laws::Eq7RateLaw::default_multiplier_F,
                                                        with_q ? settings.transition_exponent_start : 1.);
    // The unknowns: ln of each coefficient of the form (ln alpha, ln beta[, ...][, ln q]), then logit phi.
    PluginParameterValues unknowns = start->coefficients();
    if (with_q) unknowns.emplace_back("Transition exponent", rate_law_parameter(*start, "Transition exponent"));
    std::size_t n = 0;
    for (const ConvergenceTimes &d : data) n += d.levels.size();
    const std::size_t m = unknowns.size(), p = m + (with_phi ? 1 : 0);
    if (m == 0)
      throw InputError("trajectory fit: the rate law '" + start->description() + "' has no coefficients to fit");
    if (n <= p)
      throw InputError("eq. 7 trajectory fit: " + std::to_string(n) + " convergence levels for " + std::to_string(p) +
                       " coefficients; add cases or samples per case");
    auto law_at = [&](const std::vector<double> &x) {
      PluginParameterValues v = unknowns;
      for (std::size_t i = 0; i < m; ++i)
        {
          v[i].second = std::exp(x[i]);
          // A coefficient the data do not pin down can run off to 0 or infinity along a flat valley.
          if (!(std::isfinite(v[i].second) && v[i].second > 0.))
            throw InputError("trajectory fit: '" + v[i].first + "' ran off to " + (x[i] < 0. ? "0" : "infinity") +
                             ": the " + std::to_string(data.size()) +
                             " case(s) do not determine it (e.g. dissolution-controlled, fast-film cases alone "
                             "leave Beta free, film-controlled ones Alpha); add cases in the other regime, or "
                             "fit fewer coefficients");
        }
      return rate_law_with(*start, v);
    };

    LeastSquaresProblem problem;
    problem.n_residuals = n;
    FlatFractionPaths paths(data);
    problem.residuals = [&](const std::vector<double> &x, std::vector<double> &f) {
      const std::unique_ptr<RateLaw> law = law_at(x);
      if (with_phi) paths.set(logistic(x.back()));
      std::size_t i = 0;
      for (std::size_t k = 0; k < data.size(); ++k)
        {
          const ConvergenceTimes &d = data[k];
          const std::vector<double> t = (with_phi ? paths.path(k) : d.path).times_to_convergence(*law, d.levels);
          for (std::size_t j = 0; j < t.size(); ++j) f[i++] = std::log(t[j] / d.fem_times[j]);
        }
    };
    std::vector<double> x0;
    for (const auto &u : unknowns) x0.push_back(std::log(u.second));
    if (with_phi)
      {
        const double phi0 = std::min(settings.flat_fraction_start, 0.999);
        x0.push_back(std::log(phi0 / (1. - phi0)));
      }
    const LeastSquaresResult solution =
      solve_least_squares(problem, x0, settings.max_iterations, "least squares on the convergence times");
    return convergence_time_fit_result(solution, unknowns, law_at(solution.x), with_phi);
  }

  Eq7FitResult convergence_time_fit_result(const LeastSquaresResult &solution, const PluginParameterValues &unknowns,
                                           std::shared_ptr<const RateLaw> law, bool with_phi)
  {
    // The law's part: the first m unknowns (their covariance block), each by the delta method.
    const std::size_t m = unknowns.size(), p = solution.x.size();
    Eq7FitResult r;
    r.n_parameters = m;
    r.iterations = solution.iterations;
    r.stop_criterion = solution.stop_criterion;
    r.residuals = solution.residuals;
    r.residual_quantity = "ln time to convergence level";
    r.rms_residual = solution.rms_residual;
    r.max_abs_residual = solution.max_abs_residual;
    r.median_abs_residual = solution.median_abs_residual;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b) r.log_covariance.push_back(solution.covariance[a * p + b]);
    for (std::size_t i = 0; i < m; ++i)
      {
        const double ln_error = std::sqrt(solution.covariance[i * p + i]);
        const double c = std::exp(solution.x[i]), e = c * ln_error;
        if (!(ln_error <= 1.))
          {
            r.undetermined.push_back(unknowns[i].first);
            std::cerr << "pscreep: warning: trajectory fit: '" << unknowns[i].first << "' = " << c
                      << " is not determined by the cases (standard error of its ln " << ln_error
                      << " > 1); the fitted law is not meaningful: add cases or convergence levels, or fit "
                         "fewer coefficients\n";
          }
        r.coefficients.emplace_back(unknowns[i].first, c);
        r.coefficient_errors.emplace_back(unknowns[i].first, e);
        if (unknowns[i].first == "Alpha") std::tie(r.alpha, r.alpha_error) = std::make_pair(c, e);
        if (unknowns[i].first == "Beta") std::tie(r.beta, r.beta_error) = std::make_pair(c, e);
        if (unknowns[i].first == "Transition exponent")
          std::tie(r.transition_exponent, r.transition_exponent_error) = std::make_pair(c, e);
      }
    r.law = std::move(law);
    if (with_phi)
      {
        r.flat_fraction = logistic(solution.x.back());
        r.flat_fraction_error = r.flat_fraction * (1. - r.flat_fraction) * std::sqrt(solution.covariance.back());
      }
    return r;
  }
}  // namespace pscreep::calibration
