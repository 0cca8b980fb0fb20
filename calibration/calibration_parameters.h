// Parameters of `pscreep calibrate` (and of `pscreep report`, which reads the calibrate
// run's parameters.prm): the case matrix (section Calibration), the held-out cases (section
// Validation, the same lists; a list left empty takes Calibration's, all empty: none), the
// fit, the report levels, and the contact-FEM settings every case runs with.
#pragma once

#include "calibration_case.h"
#include "eq7_fit.h"

#include "../common/material.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace pscreep
{
  struct CalibrationSettings
  {
    std::vector<CalibrationCase> cases;             // fitted
    std::vector<CalibrationCase> validation_cases;  // held out: run, cached and reported, never fitted
    unsigned int samples_per_case = 40;
    Eq7FitSettings fit;
    std::vector<double> report_convergence_fractions{0.01, 0.02, 0.05};  // centre convergence / R
    Material material;

    /// The calibration cases, then the validation cases (the order of the sweep's series).
    std::vector<CalibrationCase> all_cases() const;
  };

  void declare_calibration_parameters(dealii::ParameterHandler &prm);
  /// Reads and validates (InputError for empty or non-physical lists).
  CalibrationSettings parse_calibration_parameters(dealii::ParameterHandler &prm);
  /// Every parameter that changes what a case computes (all but the Calibration, Validation
  /// and Report sections), as text: cached cases computed with other settings are computed again.
  std::string fem_key(const dealii::ParameterHandler &prm);
}  // namespace pscreep
