#include "apparent_parameters.h"

#include "line_fit.h"

#include "../common/input_error.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace pscreep::analysis
{
  namespace
  {
    std::string key(double x)
    {
      std::ostringstream s;
      s.precision(6);
      s << x;
      return s.str();
    }

    std::string variable_name(ApparentQuantity q)
    {
      switch (q)
        {
          case ApparentQuantity::stress_exponent: return "pressure";
          case ApparentQuantity::activation_enthalpy: return "temperature";
          default: return "grain radius";
        }
    }

    nlohmann::json fixed_conditions(ApparentQuantity q, const CreepConditions &c)
    {
      nlohmann::json j;
      if (q != ApparentQuantity::stress_exponent) j["pressure_Pa"] = c.pressure;
      if (q != ApparentQuantity::activation_enthalpy) j["temperature_K"] = c.temperature;
      if (q != ApparentQuantity::grain_size_exponent) j["mean_radius_m"] = c.mean_radius;
      return j;
    }

    std::string group_key(ApparentQuantity q, const CreepConditions &c)
    {
      std::string k = c.geometry + "|" + key(c.film_retardation);
      if (q != ApparentQuantity::stress_exponent) k += "|p" + key(c.pressure);
      if (q != ApparentQuantity::activation_enthalpy) k += "|T" + key(c.temperature);
      if (q != ApparentQuantity::grain_size_exponent) k += "|r" + key(c.mean_radius);
      return k;
    }

    ApparentValue value_at(const ApparentFamily &f, const std::vector<AnalysedRun> &runs, double eps)
    {
      ApparentValue v;
      v.strain = eps;
      std::vector<double> x, y;
      std::set<std::string> distinct;
      for (std::size_t i : f.members)
        {
          const double rate = rate_at_strain(runs[i], eps);
          if (!(rate > 0.)) continue;
          x.push_back(family_variable(f.quantity, runs[i].run.conditions));
          y.push_back(std::log(rate));
          distinct.insert(key(x.back()));
        }
      v.runs = x.size();
      if (distinct.size() < 2)
        {
          v.note = "not available: fewer than two runs with different " + variable_name(f.quantity) + " reach strain " +
                   format_number(eps);
          return v;
        }
      const LineFit fit = fit_line(x, y);
      v.available = true;
      v.value = slope_factor(f.quantity) * fit.slope;
      v.uncertainty = fit.points > 2 ? std::abs(slope_factor(f.quantity)) * fit.slope_standard_error : -1.;
      v.r_squared = fit.r_squared;
      return v;
    }
  }  // namespace

  double family_variable(ApparentQuantity q, const CreepConditions &c)
  {
    switch (q)
      {
        case ApparentQuantity::stress_exponent: return std::log(c.pressure);
        case ApparentQuantity::activation_enthalpy: return 1. / c.temperature;
        default: return std::log(2. * c.mean_radius);
      }
  }

  double slope_factor(ApparentQuantity q)
  {
    switch (q)
      {
        case ApparentQuantity::stress_exponent: return 1.;
        case ApparentQuantity::activation_enthalpy: return -gas_constant / 1e3;
        default: return -1.;
      }
  }

  std::string symbol(ApparentQuantity q)
  {
    switch (q)
      {
        case ApparentQuantity::stress_exponent: return "n";
        case ApparentQuantity::activation_enthalpy: return "H";
        default: return "m";
      }
  }

  double rate_at_strain(const AnalysedRun &r, double eps)
  {
    const double t = r.curve.time_at_strain(eps);
    if (!(t > 0.)) return -1.;
    return r.curve.strain_rate(t);
  }

  nlohmann::json ApparentFamily::to_json(const std::vector<AnalysedRun> &runs) const
  {
    nlohmann::json names = nlohmann::json::array();
    for (std::size_t i : members) names.push_back(runs[i].run.name);
    nlohmann::json vals = nlohmann::json::array();
    for (const auto &v : values)
      {
        nlohmann::json j = {{"strain", v.strain}, {"available", v.available}, {"runs", v.runs}};
        if (v.available)
          {
            j["value"] = v.value;
            j["uncertainty"] = v.uncertainty >= 0. ? nlohmann::json(v.uncertainty) : nlohmann::json(nullptr);
            j["r_squared"] = v.r_squared;
          }
        else j["note"] = v.note;
        vals.push_back(j);
      }
    return {{"quantity", symbol(quantity)},
            {"unit", quantity == ApparentQuantity::activation_enthalpy ? "kJ/mol" : "1"},
            {"geometry", geometry},
            {"film_retardation", film_retardation},
            {"fixed", fixed},
            {"runs", names},
            {"values", vals}};
  }

  std::vector<ApparentFamily> apparent_parameters(const std::vector<AnalysedRun> &runs,
                                                  const std::vector<double> &strain_levels)
  {
    std::vector<ApparentFamily> families;
    for (ApparentQuantity q : {ApparentQuantity::stress_exponent, ApparentQuantity::activation_enthalpy,
                               ApparentQuantity::grain_size_exponent})
      {
        std::map<std::string, std::vector<std::size_t>> groups;
        for (std::size_t i = 0; i < runs.size(); ++i) groups[group_key(q, runs[i].run.conditions)].push_back(i);
        for (const auto &[k, members] : groups)
          {
            std::set<std::string> distinct;
            for (std::size_t i : members) distinct.insert(key(family_variable(q, runs[i].run.conditions)));
            if (distinct.size() < 2) continue;  // not a family: nothing varies
            ApparentFamily f;
            f.quantity = q;
            const CreepConditions &c = runs[members.front()].run.conditions;
            f.geometry = c.geometry;
            f.film_retardation = c.film_retardation;
            f.fixed = fixed_conditions(q, c);
            f.members = members;
            for (double eps : strain_levels) f.values.push_back(value_at(f, runs, eps));
            families.push_back(std::move(f));
          }
      }
    return families;
  }
}  // namespace pscreep::analysis
