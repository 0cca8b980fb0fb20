#include "law_file_checks.h"

#include "input_error.h"

#include <cmath>

namespace pscreep
{
  namespace
  {
    bool finite_number(const nlohmann::json &x) { return x.is_number() && std::isfinite(x.get<double>()); }
  }  // namespace

  void check_calibrated_law_file(const nlohmann::json &j, const std::string &what)
  {
    if (!j.is_object() || !j.contains("format") || j["format"] != "pscreep calibrated eq. 7 law")
      throw InputError(what + ": not a calibrated law file (its format is not \"pscreep calibrated eq. 7 law\")");
    if (!j.contains("format_version") || !j["format_version"].is_number_integer() || j["format_version"] != 1)
      throw InputError(what + ": format_version " +
                       (j.contains("format_version") ? j["format_version"].dump() : "missing") +
                       ", this pscreep reads version 1");
    if (!j.contains("coefficients") || !j["coefficients"].is_object()) throw InputError(what + ": no coefficients");
    for (const char *key : {"alpha", "beta"})
      if (!j["coefficients"].contains(key) || !finite_number(j["coefficients"][key]) ||
          !(j["coefficients"][key].get<double>() > 0.))
        throw InputError(what + ": coefficient " + key + " is not a finite number > 0");
    if (!j.contains("validity")) return;
    for (const char *key : {"temperature", "film_retardation", "grain_radius", "contact_radius", "mean_stress"})
      {
        const nlohmann::json &v =
          j["validity"].is_object() && j["validity"].contains(key) ? j["validity"][key] : nlohmann::json();
        if (!v.is_array() || v.size() != 2 || !finite_number(v[0]) || !finite_number(v[1]) ||
            !(v[0].get<double>() >= 0. && v[0].get<double>() <= v[1].get<double>()))
          throw InputError(what + ": validity range '" + key + "' is not [low, high] with 0 <= low <= high");
      }
  }
}  // namespace pscreep
