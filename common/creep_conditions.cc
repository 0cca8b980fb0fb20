#include "creep_conditions.h"

#include "input_error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace pscreep
{
  nlohmann::json conditions_json(const CreepConditions &c)
  {
    return {{"geometry", c.geometry},
            {"temperature_K", c.temperature},
            {"pressure_Pa", c.pressure},
            {"film_retardation", c.film_retardation},
            {"mean_radius_m", c.mean_radius}};
  }

  CreepConditions read_conditions(const nlohmann::json &j, const std::string &where)
  {
    if (!j.is_object()) throw InputError(where + ": no 'conditions' block");
    const auto positive = [&](const char *key) {
      if (!j.contains(key) || !j[key].is_number())
        throw InputError(where + ": 'conditions' has no number '" + key + "'");
      const double x = j[key].get<double>();
      if (!(std::isfinite(x) && x > 0.)) throw InputError(where + ": conditions '" + key + "' must be > 0");
      return x;
    };
    CreepConditions c;
    if (!j.contains("geometry") || !j["geometry"].is_string())
      throw InputError(where + ": 'conditions' has no 'geometry'");
    c.geometry = j["geometry"].get<std::string>();
    if (c.geometry == "3d_strain_rate")
      throw InputError(where + ": a strain-rate run (geometry '3d_strain_rate') has its strain prescribed: "
                               "there is no creep law to fit to it");
    if (c.geometry != "3d" && c.geometry != "3d_oedometric" && c.geometry != "3d_triaxial" &&
        c.geometry != "1d_isostatic" && c.geometry != "1d_oedometric")
      throw InputError(where + ": unknown geometry '" + c.geometry +
                       "' (3d, 3d_oedometric, 3d_triaxial, 1d_isostatic, 1d_oedometric)");
    c.temperature = positive("temperature_K");
    c.pressure = positive("pressure_Pa");
    c.film_retardation = positive("film_retardation");
    c.mean_radius = positive("mean_radius_m");
    return c;
  }
}  // namespace pscreep
