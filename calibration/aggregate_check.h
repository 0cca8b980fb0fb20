// What the calibration changes for the aggregate: one pack is prepared, and its 3-D creep at
// one temperature and pressure is run with the default eq. 7 and with the calibrated law, at
// each film retardation of the check, through the `pscreep aggregate` command itself. The
// times to the report strains and porosities of each, side by side, go into the error report
// (section `Aggregate check`, off by default: it costs about a minute at 240 spheres).
#pragma once

#include "../common/parameters.h"

#include <nlohmann/json.hpp>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace pscreep::calibration
{
  struct AggregateCheckParameters
  {
    bool enabled = false;
    unsigned int spheres = 240;
    long seed = 1;
    double temperature = 873.;  // K
    double pressure = 80e6;     // Pa
    NumberList film_retardations{"1, 1e-3"};
    NumberList report_strains{"0.01, 0.05, 0.1"};  // phi = 0.15 comes at about 10.6 % strain (default pack)
    double stop_porosity = 0.15;

    void add_parameters(dealii::ParameterHandler &prm);  // section "Aggregate check"
    void validate() const;
  };

  /// Runs the check into `directory` (rewritten: pack/ and one directory per law and f_r) with
  /// the calibrated law of `law_file`; the Material entries of `calibration` that the
  /// aggregate also has are copied, so both sides use the same quartz. Returns the table as
  /// JSON: {"conditions": {...}, "runs": [{law, film_retardation, time_at_strain,
  /// time_at_porosity, rate_law_validity, directory}, ...]}.
  nlohmann::json run_aggregate_check(const AggregateCheckParameters &check, dealii::ParameterHandler &calibration,
                                     const std::string &law_file, const std::string &directory);

  /// The check's table in Markdown (one row per law and f_r, one column per strain/porosity).
  std::string aggregate_check_markdown(const nlohmann::json &check);
}  // namespace pscreep::calibration
