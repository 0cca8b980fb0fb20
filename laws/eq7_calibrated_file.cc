#include "eq7_calibrated_file.h"

#include "../common/input_error.h"
#include "../common/parameters.h"

#include <array>
#include <cmath>

namespace pscreep::laws
{
  namespace
  {
    const char *const format_name = "pscreep calibrated eq. 7 law";
    const char *const range_keys[] = {"temperature", "film_retardation", "grain_radius", "contact_radius",
                                      "mean_stress"};

    // The ranges of ValidityRanges in the order of range_keys.
    template <class Ranges>
    auto ranges_of(Ranges &v)
    {
      using Range = decltype(&v.temperature[0]);  // double * or const double *
      return std::array<Range, 5>{{v.temperature, v.film_retardation, v.grain_radius, v.contact_radius, v.mean_stress}};
    }
    // A law file is read only if it says what it is, in a version this code writes, with
    // finite coefficients > 0 and ranges [low, high], 0 <= low <= high.
    void check_law_file(const nlohmann::json &j, const std::string &what)
    {
      if (!j.is_object() || !j.contains("format") || j["format"] != format_name)
        throw InputError(what + ": not a calibrated law file (format is not \"" + format_name + "\")");
      if (!j.contains("format_version") || !j["format_version"].is_number_integer() || j["format_version"] != 1)
        throw InputError(what + ": format_version " +
                         (j.contains("format_version") ? j["format_version"].dump() : "missing") +
                         ", this pscreep reads version 1");
      for (const char *key : {"alpha", "beta"})
        {
          const auto &c = j.at("coefficients").at(key);
          if (!c.is_number() || !std::isfinite(c.get<double>()) || !(c.get<double>() > 0.))
            throw InputError(what + ": coefficient " + key + " is not a finite number > 0");
        }
      if (j.contains("validity"))
        for (const char *key : range_keys)
          {
            const auto &r = j.at("validity").at(key);
            if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number() ||
                !(std::isfinite(r[0].get<double>()) && std::isfinite(r[1].get<double>()) && r[0].get<double>() >= 0. &&
                  r[0].get<double>() <= r[1].get<double>()))
              throw InputError(what + ": validity range '" + key + "' is not [low, high] with 0 <= low <= high");
          }
    }
  }  // namespace

  nlohmann::json calibrated_law_file_json(const CalibratedEq7Law &law)
  {
    nlohmann::json j = law.statistics;
    j["format"] = format_name;
    j["format_version"] = 1;
    j["coefficients"] = {{"alpha", law.alpha}, {"beta", law.beta}, {"transition_exponent", law.transition_exponent}};
    const auto r = ranges_of(law.validity);
    for (std::size_t i = 0; i < r.size(); ++i) j["validity"][range_keys[i]] = {r[i][0], r[i][1]};
    j["units"] = {{"temperature", "K"}, {"grain_radius", "m"}, {"contact_radius", "m"},  {"mean_stress", "Pa"},
                  {"alpha", "1"},       {"beta", "1"},         {"film_retardation", "1"}};
    j["provenance"] = law.provenance;
    if (!law.flat_geometry.is_null()) j["flat_geometry"] = law.flat_geometry;
    if (!law.rate_law.is_null())
      {
        j["rate_law"] = law.rate_law;
        for (auto it = law.rate_law.begin(); it != law.rate_law.end(); ++it)
          if (it.key() != "model" && !j["coefficients"].contains(it.key())) j["coefficients"][it.key()] = it.value();
      }
    return j;
  }

  std::string CalibratedEq7Law::model() const
  {
    return rate_law.is_null() ? Eq7RateLaw::registered_name : rate_law.at("model").get<std::string>();
  }

  std::unique_ptr<RateLaw> read_calibrated_rate_law(const std::string &path, const std::string &parameter,
                                                    const std::string &model, double multiplier_F)
  {
    const CalibratedEq7Law c = read_calibrated_law_file(path, parameter);
    const std::string what = "parameter '" + parameter + "' = '" + path + "'";
    if (c.model() != model)
      throw InputError(what + ": the file holds a law of the form '" + c.model() + "'; set 'Rate law/Model' = '" +
                       c.model() + "' (the run's is '" + model + "')");
    std::unique_ptr<RateLaw> law;
    if (c.rate_law.is_null()) law = std::make_unique<Eq7RateLaw>(c.alpha, c.beta, multiplier_F, c.transition_exponent);
    else
      {
        nlohmann::json form = c.rate_law;
        form[plugin_json_key("Rate multiplier F")] = multiplier_F;
        law = rate_law_from_json(form, what + ": rate_law");
      }
    law->source = "calibrated, from " + path;
    law->validity = c.validity;
    law->flat_geometry = flat_geometry_from_json(c.flat_geometry, what);
    return law;
  }

  std::unique_ptr<RateLaw> create_eq7_form(const Eq7RateLaw::Parameters &p, const std::string &model,
                                           const std::function<std::unique_ptr<RateLaw>(const Eq7RateLaw &)> &make)
  {
    if (!p.coefficients_file.empty())
      return read_calibrated_rate_law(p.coefficients_file, "Rate law/Coefficients file", model, p.multiplier_F);
    const auto eq7 = Eq7RateLaw::create(p);
    return make(static_cast<const Eq7RateLaw &>(*eq7));
  }

  CalibratedEq7Law read_calibrated_law_file(const std::string &path, const std::string &parameter)
  {
    CalibratedEq7Law law;
    try
      {
        const nlohmann::json j = nlohmann::json::parse(read_text_file(path));
        check_law_file(j, "parameter '" + parameter + "' = '" + path + "'");
        law.alpha = j.at("coefficients").at("alpha").get<double>();
        law.beta = j.at("coefficients").at("beta").get<double>();
        law.transition_exponent = j.at("coefficients").value("transition_exponent", 1.);
        if (j.contains("validity"))
          {
            const auto r = ranges_of(law.validity);
            for (std::size_t i = 0; i < r.size(); ++i)
              for (int k = 0; k < 2; ++k) r[i][k] = j.at("validity").at(range_keys[i]).at(k).get<double>();
            law.validity.known = true;
          }
        law.provenance = j.value("provenance", nlohmann::json::object());
        if (j.contains("flat_geometry")) law.flat_geometry = j["flat_geometry"];
        if (j.contains("rate_law"))
          {
            law.rate_law = j["rate_law"];
            if (!law.rate_law.is_object() || !law.rate_law.contains("model") || !law.rate_law["model"].is_string())
              throw InputError("parameter '" + parameter + "' = '" + path + "': rate_law has no \"model\" name");
          }
      }
    catch (const nlohmann::json::exception &e)
      {
        throw InputError("parameter '" + parameter + "' = '" + path + "': not a calibrated law file (" + e.what() +
                         ")");
      }
    return law;
  }
}  // namespace pscreep::laws
