// One contact evolved by eq. 7 alone, at constant force: d(Delta u)/dt = rate(N, a), where a
// follows from the contact law (Digby) with the flat a0 of the flat geometry (the dissolved
// caps by default). This is what the aggregate model does at every contact; the error report
// compares it with the contact FEM.
#pragma once

#include "../common/contact_family.h"
#include "../common/flat_geometry.h"
#include "../common/contact_law.h"
#include "../common/material.h"
#include "../common/rate_law.h"

#include <vector>

namespace pscreep::calibration
{
  struct Eq7TrajectoryCase
  {
    ContactFamily family = ContactFamily::grain_grain;  // two grains of radius R, or one on a wall
    double grain_radius = 40e-6;                        // R, m
    double force = 0.5;                                 // N, N
    double initial_flat_radius = 0.;                    // a0 at t = 0, m
    double temperature = 873.;                          // K
    double film_retardation = 1.;
  };

  /// The contact of a case at its constant force, as a function of the dissolved thickness
  /// Delta u: the flat of the flat geometry, the contact law's state and the centre convergence.
  class ContactAtConstantForce
  {
  public:
    ContactAtConstantForce(const Eq7TrajectoryCase &c, const Material &material, const NormalContactLaw &contact_law,
                           const FlatGeometry &geometry = default_flat_geometry());
    /// The elastic flat of the geometry: from the cap's flat at h0(0) - Delta u and the initial flat.
    double flat_radius(double delta_u) const
    {
      return geometry_.elastic_flat_radius(contact_.flat_radius(h0_initial_ - delta_u), a0_start_, delta_u);
    }
    /// The flat of the stressed radius: the geometry's stressed flat.
    double stressed_flat_radius(double delta_u) const
    {
      return geometry_.stressed_flat_radius(contact_.flat_radius(h0_initial_ - delta_u), a0_start_);
    }
    /// The rate law's a0: the geometry's law flat (the stressed flat unless it counts a prepared flat otherwise).
    double law_flat_radius(double delta_u) const
    {
      return geometry_.law_flat_radius(contact_.flat_radius(h0_initial_ - delta_u), a0_start_);
    }
    /// The contact law's state at the geometry's flat; its radius is that of the geometry's
    /// stressed flat (the same flat for the cap).
    ContactState state(double delta_u) const;
    /// Delta u + Delta h(Delta u) - Delta h(0), m.
    double convergence(double delta_u) const { return delta_u + state(delta_u).approach - approach0_; }
    double approach0() const { return approach0_; }
    /// The unloaded centre(-to-wall) distance at t = 0, m (Delta u must stay below it).
    double initial_centre_distance() const { return h0_initial_; }

  private:
    const NormalContactLaw &law_;
    const FlatGeometry &geometry_;
    FamilyContact contact_;
    double force_, E_star_, r_ij_, a0_start_, h0_initial_, approach0_;
  };

  struct Eq7Trajectory
  {
    std::vector<double> time, delta_u, contact_radius, flat_radius, rate;  // s, m, m, m, m/s
    std::vector<double> elastic_approach;                                  // Delta h of the contact law at the force, m
    /// Centre convergence since t = 0: Delta u + Delta h - Delta h(0), m.
    std::vector<double> convergence;
  };

  /// Integrates until Delta u reaches `delta_u_end` (m), with the embedded integrator at
  /// `relative_tolerance`.
  Eq7Trajectory integrate_eq7_trajectory(const Eq7TrajectoryCase &c, const Material &material, const RateLaw &law,
                                         double delta_u_end, double relative_tolerance = 1e-6,
                                         const NormalContactLaw &contact_law = default_contact_law(),
                                         const FlatGeometry &geometry = default_flat_geometry());

  /// Time at which a monotone series `values(time)` reaches `target`, by linear interpolation
  /// in (ln t, value) between samples (the series grow geometrically in time); -1 if never.
  double time_to_reach(const std::vector<double> &time, const std::vector<double> &values, double target);
}  // namespace pscreep::calibration
