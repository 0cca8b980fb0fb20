// Parameters of `pscreep calibrate` (and of `pscreep report`, which reads the calibrate
// run's parameters.prm): the case matrix, the fit, the report levels, and the contact-FEM
// settings every case runs with.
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
    std::vector<CalibrationCase> cases;
    unsigned int samples_per_case = 40;
    Eq7FitSettings fit;
    std::vector<double> report_delta_u_fractions{0.01, 0.02, 0.05};
    Material material;
  };

  void declare_calibration_parameters(dealii::ParameterHandler &prm);
  /// Reads and validates (InputError for empty or non-physical lists).
  CalibrationSettings parse_calibration_parameters(dealii::ParameterHandler &prm);
  /// Every parameter that changes what a case computes (all but the Calibration matrix and
  /// Report sections), as text: cached cases computed with other settings are computed again.
  std::string fem_key(const dealii::ParameterHandler &prm);
}  // namespace pscreep
