// Writes the eq. 7 error report into a directory: report.h5, summary.json, report.md, and
// (through scripts/plot_eq7_report.py, if python3 with h5py and matplotlib is there) the PNG
// figures and report.html.
#pragma once

#include "calibration_parameters.h"

#include "../laws/eq7_rate_law.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pscreep::calibration
{
  /// The laws: eq7_default, eq7_calibrated (`calibrated_law`), both with the settings' flat
  /// geometry, then settings.compared_laws (calibration/compared_laws.h; the fitted ones' law
  /// files in directory/compared_laws/, with `provenance`, null: fit_provenance()).
  /// `series`: those of settings.all_cases() (calibration, then validation); `aggregate_check`:
  /// the table of run_aggregate_check, or null. Returns the report's summary (also written to
  /// directory/summary.json).
  nlohmann::json write_error_report(const std::string &directory, const CalibrationParameters &settings,
                                    const std::vector<ContactRunSeries> &series, const RateLaw &calibrated_law,
                                    const nlohmann::json &aggregate_check = nullptr,
                                    const nlohmann::json &provenance = nullptr);
}  // namespace pscreep::calibration
