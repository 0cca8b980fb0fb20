#include "calibrated_law.h"

#include "convergence_time_fit.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <algorithm>
#include <cmath>

namespace pscreep::calibration
{
  std::vector<RateSample> fit_samples(const CalibrationCase &c, const ContactRunSeries &s, const Material &material,
                                      unsigned int samples)
  {
    const std::vector<double> &a = s.contact_radius;
    for (std::size_t i = 1; i < a.size(); ++i)
      if (a[i] < a[i - 1])
        throw InputError("case " + c.id() + ": the contact radius of the FEM series is not monotone");
    const double la0 = std::log(a.front()), la1 = std::log(a.back());
    if (!(la1 > la0) || samples < 2) throw InputError("case " + c.id() + ": the contact did not grow; nothing to fit");
    const ContactKinetics k = material.kinetics(c.conditions.temperature, c.conditions.film_retardation);
    std::vector<RateSample> out;
    std::size_t j = 1;
    for (unsigned int m = 0; m < samples; ++m)
      {
        const double la = la0 + (la1 - la0) * m / (samples - 1.);
        while (j + 1 < a.size() && std::log(a[j]) < la) ++j;
        const double x0 = std::log(a[j - 1]), x1 = std::log(a[j]);
        const double w = x1 > x0 ? std::clamp((la - x0) / (x1 - x0), 0., 1.) : 1.;
        RateSample r;
        r.kinetics = k;
        r.force = s.force;
        r.radius = std::exp(la);
        r.rate = std::exp((1. - w) * std::log(s.dissolution_rate[j - 1]) + w * std::log(s.dissolution_rate[j]));
        out.push_back(r);
      }
    return out;
  }

  ValidityRanges covered_ranges(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series)
  {
    ValidityRanges v;
    v.known = true;
    auto widen = [](double range[2], double x, bool first) {
      if (first) range[0] = range[1] = x;
      range[0] = std::min(range[0], x);
      range[1] = std::max(range[1], x);
    };
    for (std::size_t i = 0; i < cases.size(); ++i)
      {
        const bool first = i == 0;
        widen(v.temperature, cases[i].conditions.temperature, first);
        widen(v.film_retardation, cases[i].conditions.film_retardation, first);
        widen(v.grain_radius, cases[i].conditions.grain_radius, first);
        const ContactRunSeries &s = series[i];
        for (std::size_t j = 0; j < s.contact_radius.size(); ++j)
          {
            const double a = s.contact_radius[j];
            widen(v.contact_radius, a, first && j == 0);
            widen(v.mean_stress, s.force / (pi * a * a), first && j == 0);
          }
      }
    return v;
  }

  nlohmann::json calibrated_law_json(const Eq7FitResult &fit, const ValidityRanges &v, const nlohmann::json &provenance,
                                     const FlatGeometry &geometry)
  {
    laws::CalibratedEq7Law law;
    law.alpha = fit.alpha;
    law.beta = fit.beta;
    law.transition_exponent = fit.transition_exponent;
    law.validity = v;
    law.statistics["standard_errors"] = {
      {"alpha", fit.alpha_error}, {"beta", fit.beta_error}, {"transition_exponent", fit.transition_exponent_error}};
    // The dissolution-rate fit has 2 or 3 unknowns (alpha, beta[, q]); the trajectory fit names its own.
    bool fitted_q = fit.coefficients.empty() && fit.n_parameters == 3;
    for (const auto &c : fit.coefficients) fitted_q = fitted_q || c.first == "Transition exponent";
    law.statistics["fitted_transition_exponent"] = fitted_q;
    law.statistics["log_parameter_covariance"] = fit.log_covariance;
    law.statistics["residuals"] = {{"quantity", fit.residual_quantity},
                                   {"n_samples", fit.residuals.size()},
                                   {"rms", fit.rms_residual},
                                   {"median_abs", fit.median_abs_residual},
                                   {"max_abs", fit.max_abs_residual}};
    const bool fitted = fit.flat_fraction > 0.;
    if (fit.law && fit.law->name() != laws::Eq7RateLaw::registered_name)
      {
        law.rate_law = rate_law_json(*fit.law);
        law.rate_law.erase(plugin_json_key("Rate multiplier F"));  // the run's input
        for (const auto &[entry, error] : fit.coefficient_errors)
          law.statistics["standard_errors"][plugin_json_key(entry)] = error;
      }
    law.flat_geometry = flat_geometry_json(fitted ? *flat_fraction_geometry(geometry, fit.flat_fraction) : geometry);
    law.flat_geometry["fitted"] = fitted;
    if (fitted) law.flat_geometry["flat_fraction_error"] = fit.flat_fraction_error;
    law.provenance = provenance;
    return laws::calibrated_law_file_json(law);
  }

  std::unique_ptr<RateLaw> read_fitted_law(const std::string &law_file)
  {
    return laws::read_calibrated_rate_law(law_file, "calibrated law file",
                                          laws::read_calibrated_law_file(law_file, "calibrated law file").model(),
                                          laws::Eq7RateLaw::default_multiplier_F);
  }

  std::shared_ptr<const FlatGeometry> fitted_flat_geometry(const std::string &law_file)
  {
    const laws::CalibratedEq7Law law = laws::read_calibrated_law_file(law_file, "calibrated law file");
    if (law.flat_geometry.is_null()) return nullptr;
    return flat_geometry_from_json(law.flat_geometry, "calibrated law file '" + law_file + "'");
  }
}  // namespace pscreep::calibration
