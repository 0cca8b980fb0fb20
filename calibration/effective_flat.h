// The effective flat of a FEM contact (docs/calibrated_laws.md, "The flat geometry"): the flat
// radius a0_eff for which the contact law (Digby) at the case's force gives the FEM's elastic
// approach. With a0 = a0_eff(Delta u) the one-contact model reproduces the FEM's centre
// convergence c(Delta u) exactly; the flat geometries are laws for a0_eff. The report writes it
// for every FEM step (report.h5, fem/effective_flat_radius).
#pragma once

#include "calibration_case.h"

#include <vector>

namespace pscreep::calibration
{
  /// The a0 >= 0 at which `law` at force N gives the approach `approach` (the approach falls
  /// monotonically as the flat grows); 0 if `approach` is at or above the approach without flat.
  double effective_flat_radius(const NormalContactLaw &law, double E_star, double r_ij, double force, double approach);

  /// Per FEM step: the effective flat of the approach Delta h_model(0) + Delta h_FEM - Delta h_FEM(0)
  /// (the model's own initial approach, so that the convergence, not the FEM's discretisation
  /// error of the absolute approach, is matched), m.
  std::vector<double> effective_flat_series(const CalibrationCase &c, const ContactRunSeries &fem,
                                            const Material &material,
                                            const NormalContactLaw &law = default_contact_law());
}  // namespace pscreep::calibration
