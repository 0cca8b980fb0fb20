// The one-contact model of the aggregate at constant force, as a path through its states.
// The contact law (Digby) and the flat geometry (common/flat_geometry.h: the cap of the
// family by default) fix the flat a0, the stressed radius a and the elastic approach Delta h
// as functions of the dissolved thickness Delta u alone; the rate law only sets how fast the
// contact moves along that path. So the time to reach Delta u under any rate law is the quadrature
//   t(Delta u) = integral_0^Delta u ds / rate(N, a(s)),
// and the centre convergence Delta u + Delta h(Delta u) - Delta h(0) does not depend on the
// law. This is the same model as integrate_eq7_trajectory (the ODE the DEM and the chain
// integrate), but smooth in the law's coefficients, which the trajectory fit needs.
#pragma once

#include "eq7_trajectory.h"

#include <vector>

namespace pscreep::calibration
{
  class ConvergencePath
  {
  public:
    /// The path of case `c` from Delta u = 0 until the centre convergence reaches
    /// `convergence_end` (m); `nodes` quadrature nodes uniform in ln Delta u over 8 decades.
    /// Throws InputError if the grain dissolves away before that convergence.
    ConvergencePath(const Eq7TrajectoryCase &c, const Material &material, double convergence_end,
                    const NormalContactLaw &contact_law = default_contact_law(),
                    const FlatGeometry &geometry = default_flat_geometry(), unsigned int nodes = 4000);

    /// Times (s) at which the contact reaches the centre convergences `levels` (m) under `law`;
    /// -1 for levels beyond the path's end.
    std::vector<double> times_to_convergence(const RateLaw &law, const std::vector<double> &levels) const;
    /// The whole path under `law`: time, Delta u, a, a0, rate, Delta h and convergence at every node.
    Eq7Trajectory trajectory(const RateLaw &law) const;

    const std::vector<double> &convergence() const { return convergence_; }

  private:
    ContactKinetics kinetics_;
    double force_;
    std::vector<double> delta_u_, radius_, flat_, law_flat_, approach_, convergence_;
    std::vector<double> cumulative_time(const RateLaw &law) const;
  };
}  // namespace pscreep::calibration
