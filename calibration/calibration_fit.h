// The fit of `pscreep calibrate`: the calibration cases only (the held-out validation cases
// never enter), with the objective of the settings (convergence times by default, or the
// instantaneous dissolution rates), and the fit data for results.h5.
#pragma once

#include "calibration_parameters.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pscreep
{
  class HDF5File;
}  // namespace pscreep

namespace pscreep::calibration
{
  struct CalibrationFit
  {
    Eq7FitResult fit;
    /// Per fit sample: the case (index into settings.cases), the abscissa (convergence level or
    /// contact radius, m) and the FEM's value (time, s, or rate, m/s).
    std::vector<double> case_index, abscissa, fem_value;
  };

  /// "convergence time" or "dissolution rate".
  std::string objective_name(const Eq7FitParameters &fit);

  /// `series` is ordered as settings.all_cases(); only the first settings.cases.size() are fitted.
  CalibrationFit fit_calibration(const CalibrationParameters &settings, const std::vector<ContactRunSeries> &series);

  /// The provenance of a law fitted to the cases of `settings` (calibrated law file): code
  /// version, time, the FEM, objective, level spacing, the cases and the held-out cases.
  nlohmann::json fit_provenance(const CalibrationParameters &settings, const std::vector<ContactRunSeries> &series);

  /// /fit_samples/... (objective dissolution rate) or /fit_levels/... (convergence time).
  void write_fit_data(const CalibrationParameters &settings, const CalibrationFit &fit, HDF5File &h5);
}  // namespace pscreep::calibration
