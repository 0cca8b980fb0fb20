// The contact FEM as the calibration's case runner: the evolution settings of
// `pscreep contact` (mesh, solvers, time stepping, stop criterion) are declared once for the
// whole matrix; each case sets the family, R, N, a0, T and f_r.
#pragma once

#include "calibration_case.h"

#include <deal.II/base/parameter_handler.h>

namespace pscreep
{
  /// Declares the contact-FEM sections (and Material) used by every case.
  void declare_fem_case_parameters(dealii::ParameterHandler &prm);
  /// Reads and validates them, and the parameters of each case; the returned runner runs one
  /// FEM evolution per case.
  CaseRunner make_fem_case_runner(dealii::ParameterHandler &prm, const std::vector<CalibrationCase> &cases);
}  // namespace pscreep
