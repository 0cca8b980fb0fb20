// The calibrated law file that `pscreep calibrate` writes and `Rate law/Coefficients file`
// reads (JSON; format in docs/calibration.md): eq. 7 coefficients, the validity ranges of
// the fit, the fit statistics and the provenance. Read and written here only.
#pragma once

#include "eq7_rate_law.h"

#include "../common/flat_geometry.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace pscreep::laws
{
  struct CalibratedEq7Law
  {
    double alpha = Eq7RateLaw::default_alpha, beta = Eq7RateLaw::default_beta,
           transition_exponent = Eq7RateLaw::default_transition_exponent;
    ValidityRanges validity;
    /// Fit statistics written as they are (standard_errors, log_parameter_covariance, ...).
    nlohmann::json statistics = nlohmann::json::object();
    nlohmann::json provenance = nlohmann::json::object();
    /// The flat geometry of the one-contact model the law was fitted with ("flat_geometry":
    /// {"model": <registered name>, <its parameters>, "fitted": ...}); null in a
    /// file written before the geometry was recorded (fitted with the cap).
    nlohmann::json flat_geometry;
    /// The law's form when it is not plain eq. 7 ("rate_law": {"model": <registered name>, <its
    /// parameters>}, common/plugin_json.h; "coefficients" then holds its fitted coefficients
    /// too); null for eq. 7 (every file written before the entry).
    nlohmann::json rate_law;
    /// "eq7" or the model of rate_law.
    std::string model() const;
  };

  // The "flat_geometry" entry: flat_geometry_json and flat_geometry_from_json (common/flat_geometry.h).

  nlohmann::json calibrated_law_file_json(const CalibratedEq7Law &law);
  /// Throws InputError naming `parameter` if the file cannot be read or is not a calibrated law.
  CalibratedEq7Law read_calibrated_law_file(const std::string &path, const std::string &parameter);
  /// The law of a calibrated law file, which must be of the form `model` (else InputError: the
  /// run names another Model), with the input's rate multiplier F, its validity ranges, its flat
  /// geometry and source "calibrated, from <path>".
  std::unique_ptr<RateLaw> read_calibrated_rate_law(const std::string &path, const std::string &parameter,
                                                    const std::string &model, double multiplier_F);
  /// The create() of a law of the form `model` built on eq. 7's entries: read from `Coefficients
  /// file` when one is set, else `make` applied to eq. 7 of the entries (Eq7RateLaw::create).
  std::unique_ptr<RateLaw> create_eq7_form(const Eq7RateLaw::Parameters &p, const std::string &model,
                                           const std::function<std::unique_ptr<RateLaw>(const Eq7RateLaw &)> &make);
}  // namespace pscreep::laws
