// The contact FEM as the calibration's case runner: the evolution settings of
// `pscreep contact` (mesh, solvers, time stepping, stop criterion) are declared once for the
// whole matrix; each case sets the family, R, N, a0, T and f_r.
#pragma once

#include "calibration_case.h"

#include "../contact_fem/contact_evolution.h"

#include <deal.II/base/parameter_handler.h>

namespace pscreep::calibration
{
  /// The contact-FEM sections (and Material) used by every case, bound to `base`.
  void add_fem_case_parameters(dealii::ParameterHandler &prm, contact_fem::EvolutionParameters &base);
  /// Validates `base` (read through `prm`, which must leave the entries each case sets at their
  /// defaults) and the parameters of each case; the returned runner runs one FEM evolution per case.
  CaseRunner make_fem_case_runner(dealii::ParameterHandler &prm, const contact_fem::EvolutionParameters &base,
                                  const std::vector<CalibrationCase> &cases);
}  // namespace pscreep::calibration
