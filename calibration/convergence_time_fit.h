// The calibration's objective: what the aggregate feels at a contact is its total centre
// convergence (dissolution plus the change of the elastic approach) against time. For every
// case, the FEM's time to reach each of a grid of convergence levels is compared with the time
// the aggregate's one-contact model (the rate law along Digby and the flat geometry, the cap
// of the family by default, calibration/convergence_path.h) takes from the same initial state at the same N.
// Residuals r = ln t_model - ln t_FEM, GSL least squares in the ln of the rate law's
// coefficients (RateLaw::coefficients(): ln alpha, ln beta for eq. 7, and ln s_H for the stress
// shape law; [ln q]) with forward-difference Jacobian (the quadrature is smooth in them).
#pragma once

#include "calibration_case.h"
#include "convergence_path.h"
#include "eq7_fit.h"

#include <vector>

namespace pscreep::calibration
{
  /// One case's data: the FEM's times to the levels and the model's path through them.
  struct ConvergenceTimes
  {
    ConvergencePath path;
    std::vector<double> levels;     // centre convergence, m
    std::vector<double> fem_times;  // s
    Eq7TrajectoryCase conditions;   // to build the path again with another flat geometry
    double convergence_end = 0.;    // m
    Material material;
    const NormalContactLaw *contact_law = nullptr;  // the path's contact law (outlives the data)
    const FlatGeometry *geometry = nullptr;         // the path's flat geometry (outlives the data)
  };

  /// `n_levels` levels between 1 % of the FEM's final convergence and the final one, uniform in
  /// ln c (`logarithmic`: every case and every factor of growth weigh the same) or in c.
  ConvergenceTimes convergence_times(const CalibrationCase &c, const ContactRunSeries &fem, const Material &material,
                                     unsigned int n_levels, bool logarithmic = false,
                                     const NormalContactLaw &contact_law = default_contact_law(),
                                     const FlatGeometry &geometry = default_flat_geometry());

  /// `geometry` with Flat fraction phi; the effective flat with phi if it has no Flat fraction.
  std::shared_ptr<const FlatGeometry> flat_fraction_geometry(const FlatGeometry &geometry, double phi);

  /// Unknowns (ln alpha, ln beta[, ln q][, logit phi]): with settings.fit_flat_fraction the paths
  /// are built again with the data's geometry at every new Flat fraction phi (the data's own
  /// paths are then not used). Throws InputError for too few levels and ConvergenceError if the
  /// iteration fails.
  Eq7FitResult fit_eq7_to_convergence_times(const std::vector<ConvergenceTimes> &data,
                                            const Eq7FitParameters &settings);
  /// The result of such a fit: `unknowns` (entry, start) name its first unknowns (ln of each),
  /// `law` is the fitted law, logit phi the last unknown if `with_phi`.
  Eq7FitResult convergence_time_fit_result(const LeastSquaresResult &solution, const PluginParameterValues &unknowns,
                                           std::shared_ptr<const RateLaw> law, bool with_phi);
}  // namespace pscreep::calibration
