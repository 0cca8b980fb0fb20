// A stand-in for the contact FEM in the calibration tests: eq. 7 with known coefficients
// integrated along Digby and a flat geometry (the cap by default) (with Digby's elastic approach, so that its centre
// convergence is the model's), so that fits and reports have a known answer.
#pragma once

#include "../../calibration/calibration_case.h"
#include "../../common/material.h"
#include "../../common/rate_law.h"

namespace pscreep_test
{
  /// The series of case `c` under `law` up to Delta u = delta_u_end_fraction R (relative
  /// tolerance `tolerance` of the integration).
  inline pscreep::calibration::ContactRunSeries
  eq7_stand_in(const pscreep::calibration::CalibrationCase &c, const pscreep::Material &material,
               const pscreep::RateLaw &law, double delta_u_end_fraction, double tolerance,
               const pscreep::FlatGeometry &geometry = pscreep::default_flat_geometry())
  {
    const pscreep::calibration::Eq7Trajectory t = pscreep::calibration::integrate_eq7_trajectory(
      c.conditions, material, law, delta_u_end_fraction * c.conditions.grain_radius, tolerance,
      pscreep::default_contact_law(), geometry);
    pscreep::calibration::ContactRunSeries s;
    s.time = t.time;
    s.delta_u = t.delta_u;
    s.contact_radius = t.contact_radius;
    s.flat_radius = t.flat_radius;
    s.elastic_approach = t.elastic_approach;
    s.dissolution_rate = t.rate;
    s.mean_dissolution_rate = t.rate;
    s.force = c.conditions.force;
    s.fem_description = "eq. 7 stand-in";
    return s;
  }
}  // namespace pscreep_test
