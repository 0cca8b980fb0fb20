// The conditions of one creep run, as the run records them in summary.json ("conditions") and
// as the analysis reads them back: the one place where their keys and units are defined.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace pscreep
{
  struct CreepConditions
  {
    std::string geometry;          // "3d", "3d_oedometric", "3d_triaxial", "1d_isostatic" or "1d_oedometric"
    double temperature = 0.;       // K
    double pressure = 0.;          // Pa: p_c (3-D, 1-D isostatic), p_x (1-D oedometric), sigma_v, sigma_3
    double film_retardation = 0.;  // f_r
    double mean_radius = 0.;       // m: the grains' mean radius, after any grain-size scaling
  };

  /// {"geometry", "temperature_K", "pressure_Pa", "film_retardation", "mean_radius_m"}.
  nlohmann::json conditions_json(const CreepConditions &c);
  /// The block written by conditions_json; throws InputError, prefixed by `where`, if a key is
  /// missing or a value is not a positive finite number.
  CreepConditions read_conditions(const nlohmann::json &j, const std::string &where);
}  // namespace pscreep
