// The apparent constitutive parameters of a set of runs at fixed strain levels:
//   n = d ln(d eps/dt) / d ln p          (runs that differ only in the pressure),
//   H = -R d ln(d eps/dt) / d(1/T)       (runs that differ only in T; reported in kJ/mol),
//   m = -d ln(d eps/dt) / d ln d, d = 2r (runs that differ only in the grain radius),
// each a least-squares line through the runs' smoothed rates at the strain level, with the
// standard error of its slope (undefined, reported null, for two runs).
// A family is the set of runs with the same geometry, f_r and the two other conditions
// (equal to 6 significant digits) and two or more values of its variable; without one, n, H
// or m is "not available" for that geometry and f_r.
#pragma once

#include "creep_run.h"
#include "smooth_creep_curve.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pscreep::analysis
{
  constexpr double gas_constant = 8.314462618;  // J/(mol K)

  enum class ApparentQuantity
  {
    stress_exponent,
    activation_enthalpy,
    grain_size_exponent
  };
  std::string symbol(ApparentQuantity q);  // "n", "H", "m"
  /// The variable of q's line fits: ln p_c, 1/T or ln d (d = 2r).
  double family_variable(ApparentQuantity q, const CreepConditions &c);
  /// The factor that turns the slope of a logarithm over family_variable into n, H [kJ/mol] or m.
  double slope_factor(ApparentQuantity q);

  struct AnalysedRun
  {
    CreepRun run;
    SmoothCreepCurve curve;
  };

  struct ApparentValue
  {
    double strain = 0.;
    bool available = false;
    std::string note;
    double value = 0., uncertainty = 0.;  // H in kJ/mol; uncertainty < 0: undefined (two runs)
    double r_squared = 0.;
    std::size_t runs = 0;
  };

  struct ApparentFamily
  {
    ApparentQuantity quantity;
    std::string geometry;
    double film_retardation = 0.;
    nlohmann::json fixed;               // the fixed conditions (SI)
    std::vector<std::size_t> members;   // indices into the analysed runs
    std::vector<ApparentValue> values;  // one per strain level
    nlohmann::json to_json(const std::vector<AnalysedRun> &runs) const;
  };

  /// d eps/dt of a run at strain `eps` (smoothed), or a negative value if the run does not
  /// cover that strain.
  double rate_at_strain(const AnalysedRun &r, double eps);

  /// Every family (two or more values of its variable) of every quantity, with its values at
  /// the strain levels; a strain level that fewer than two members reach is not available.
  std::vector<ApparentFamily> apparent_parameters(const std::vector<AnalysedRun> &runs,
                                                  const std::vector<double> &strain_levels);
}  // namespace pscreep::analysis
