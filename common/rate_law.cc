#include "rate_law.h"

#include "input_error.h"
#include "law_file_checks.h"
#include "parameters.h"

#include <deal.II/base/parameter_handler.h>

#include <iostream>
#include <sstream>

namespace pscreep
{
  namespace
  {
    bool outside(const double range[2], double v) { return v < range[0] || v > range[1]; }
    std::string describe(const char *what, const double range[2], double v, const char *unit)
    {
      std::ostringstream s;
      s << what << " = " << v << " " << unit << " is outside the calibrated range [" << range[0] << ", " << range[1]
        << "] " << unit;
      return s.str();
    }
  }  // namespace

  std::vector<std::string> ValidityRanges::conditions_outside(double T, double fr, double R) const
  {
    std::vector<std::string> v;
    if (!known) return v;
    if (outside(temperature, T)) v.push_back(describe("temperature", temperature, T, "K"));
    if (outside(film_retardation, fr)) v.push_back(describe("film retardation f_r", film_retardation, fr, ""));
    if (outside(grain_radius, R)) v.push_back(describe("grain radius", grain_radius, R, "m"));
    return v;
  }

  bool ValidityRanges::contact_outside(double force, double radius) const
  {
    if (!known || radius <= 0.) return false;
    return outside(contact_radius, radius) || outside(mean_stress, force / (pi * radius * radius));
  }

  std::vector<std::string> check_rate_law_validity(const RateLaw &law, double T, double fr, double grain_radius,
                                                   bool print_warnings)
  {
    const auto v = law.validity.conditions_outside(T, fr, grain_radius);
    for (const std::string &m : v)
      {
        if (law.validity_policy == "refuse")
          throw InputError("calibrated rate law (" + law.source + "): " + m +
                           " (set 'Rate law/Validity check = warn' to run anyway)");
        if (print_warnings) std::cerr << "pscreep: warning: calibrated rate law: " << m << "\n";
      }
    return v;
  }

  void RateLawParameters::add_parameters(dealii::ParameterHandler &prm)
  {
    law.add_parameters(prm, "Rate law");
    prm.enter_subsection("Rate law");
    add_parameter(prm, "Validity check", validity_check, "-",
                  "When the run's temperature, f_r or grain radius lie outside the validity ranges "
                  "of a calibrated coefficients file: warn (a warning, recorded in summary.json) or "
                  "refuse (an error before the run starts). Contacts whose a or mean stress leave the "
                  "ranges during a run are always counted and reported, never stopped.",
                  dealii::Patterns::Selection("warn|refuse"));
    prm.leave_subsection();
  }

  nlohmann::json rate_law_json(const RateLaw &law)
  {
    if (law.name().empty()) throw InputError("rate law '" + law.description() + "' is not a registered law");
    return plugin_json(law.name(), law.parameters());
  }

  std::unique_ptr<RateLaw> rate_law_from_json(const nlohmann::json &entry, const std::string &what)
  {
    return plugin_from_json<RateLaw>(entry, "Rate law", what);
  }

  double rate_law_parameter(const RateLaw &law, const std::string &entry)
  {
    for (const auto &[name, value] : law.parameters())
      if (name == entry) return value;
    throw InputError("rate law '" + law.description() + "' has no parameter '" + entry + "'");
  }

  std::unique_ptr<RateLaw> rate_law_with(const RateLaw &law, const PluginParameterValues &values)
  {
    nlohmann::json j = rate_law_json(law);
    for (const auto &[entry, value] : values) j[plugin_json_key(entry)] = value;
    return rate_law_from_json(j, "rate law '" + law.name() + "'");
  }

  std::unique_ptr<RateLaw> create_rate_law(const RateLawParameters &parameters)
  {
    std::unique_ptr<RateLaw> law = parameters.law.create();
    law->validity_policy = parameters.validity_check;
    return law;
  }
}  // namespace pscreep
