// From cached FEM cases to the calibrated law file: the fit samples (each case resampled
// uniformly in ln a, so every case and every stage of its growth weigh the same), the validity
// ranges covered by the cases, and the contents of the calibrated law file
// (laws/eq7_calibrated_file.h) that `Rate law/Coefficients file` reads.
#pragma once

#include "calibration_case.h"
#include "eq7_fit.h"

#include "../laws/eq7_calibrated_file.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace pscreep::calibration
{
  /// `samples` points per case, uniform in ln a between the first and the last stressed
  /// radius of the FEM series; ln(rate) interpolated linearly in ln a. Throws InputError if a
  /// does not grow monotonically.
  std::vector<RateSample> fit_samples(const CalibrationCase &c, const ContactRunSeries &s, const Material &material,
                                      unsigned int samples);

  /// The ranges of T, f_r, R, a and mean stress N/(pi a^2) that the cases cover.
  ValidityRanges covered_ranges(const std::vector<CalibrationCase> &cases, const std::vector<ContactRunSeries> &series);

  /// The calibrated law file (format documented in docs/calibration.md) of a fit made with the
  /// flat geometry `geometry` (the effective flat of the fitted phi if the fit has one); it
  /// records that geometry ("flat_geometry"), which the chain and the aggregate then use.
  nlohmann::json calibrated_law_json(const Eq7FitResult &fit, const ValidityRanges &validity,
                                     const nlohmann::json &provenance,
                                     const FlatGeometry &geometry = default_flat_geometry());

  /// The law of a calibrated law file, of the form it records (eq7 or another Rate law/Model).
  std::unique_ptr<RateLaw> read_fitted_law(const std::string &law_file);

  /// The flat geometry a calibrated law file records (its "flat_geometry" entry), or null if it
  /// records none (a file written before the entry).
  std::shared_ptr<const FlatGeometry> fitted_flat_geometry(const std::string &law_file);
}  // namespace pscreep::calibration
