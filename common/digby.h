// Digby's law for the normal contact of two truncated spheres (docs/physics.md, eqs. 5-6).
//
// Two spheres of radii r_i, r_j act like two identical spheres of radius r_ij with
// 2/r_ij = 1/r_i + 1/r_j; at zero load they touch over a flat disc of radius a0. Under the
// approach Delta h of the centres (> 0 in compression) the stressed contact radius is a and
//   N = E* [a Delta h - 2 (a^2 - a0^2)^(3/2) / (3 r_ij)],   2a^2 = a0^2 + sqrt(a0^4 + r_ij^2 Delta h^2).
// With a0 = 0 this is exactly Hertz. E* is the contact modulus (Material::contact_modulus_*).
#pragma once

#include <cmath>

namespace pscreep
{
  namespace digby
  {
    /// Equivalent radius r_ij of two spheres; pass 0 for the inverse radius of a flat wall
    /// through equivalent_radius_wall().
    double equivalent_radius(double r_i, double r_j);
    /// A grain of radius r on a flat rigid wall: r_ij = 2 r.
    inline double equivalent_radius_wall(double r) { return 2. * r; }

    /// The state of one loaded contact.
    struct ContactState
    {
      double force = 0.;      // N, N
      double radius = 0.;     // a, m (stressed contact radius; a = a0 when unloaded)
      double approach = 0.;   // Delta h, m
      double stiffness = 0.;  // dN/dDelta h = E* a, N/m (0 when open)
    };

    // Inline: the aggregate model evaluates these for every contact in every FIRE iteration
    // (they were half of a 1000-sphere preparation's CPU time as out-of-line calls).

    /// Eq. 6: stressed contact radius a(Delta h); a = a0 for Delta h <= 0.
    inline double contact_radius(double r_ij, double a0, double approach)
    {
      if (approach <= 0.) return a0;
      const double a0sq = a0 * a0;
      return std::sqrt(0.5 * (a0sq + std::sqrt(a0sq * a0sq + r_ij * r_ij * approach * approach)));
    }
    /// Eq. 5 at a known contact radius a = contact_radius(r_ij, a0, approach), approach > 0:
    /// with s^2 = a^2 - a0^2, N = (E*/r_ij)(2 a0^2 s + 4 s^3 / 3), and eq. 6 gives s =
    /// r_ij Delta h / (2a) exactly (a^2 - a0^2 over a + a0 would lose digits).
    inline double force_at_radius(double E_star, double r_ij, double a0, double approach, double a)
    {
      const double s = r_ij * approach / (2. * a);
      return E_star / r_ij * (2. * a0 * a0 * s + 4. / 3. * s * s * s);
    }
    /// Eq. 5: normal force N(Delta h); 0 for Delta h <= 0 (cohesionless).
    inline double contact_force(double E_star, double r_ij, double a0, double approach)
    {
      return approach > 0. ? force_at_radius(E_star, r_ij, a0, approach, contact_radius(r_ij, a0, approach)) : 0.;
    }
    /// Normal stiffness dN/dDelta h = E* a (0 for Delta h <= 0).
    inline double normal_stiffness(double E_star, double r_ij, double a0, double approach)
    {
      return approach > 0. ? E_star * contact_radius(r_ij, a0, approach) : 0.;
    }
    /// Force, radius and stiffness for a given approach (displacement control).
    inline ContactState state_from_approach(double E_star, double r_ij, double a0, double approach)
    {
      ContactState c;
      c.approach = approach;
      c.radius = contact_radius(r_ij, a0, approach);
      if (approach > 0.)
        {
          c.force = force_at_radius(E_star, r_ij, a0, approach, c.radius);
          c.stiffness = E_star * c.radius;
        }
      return c;
    }
    /// Radius, approach and stiffness for a given force N >= 0 (force control): the real root
    /// s of s^3 + 1.5 a0^2 s - 3 r_ij N / (4 E*) = 0, s^2 = a^2 - a0^2, in closed form (written
    /// without cancellation) and polished by one Newton step.
    ContactState state_from_force(double E_star, double r_ij, double a0, double force);
    /// Elastic energy stored in the contact, U(Delta h) = integral of N d(Delta h), J.
    /// (Closed form; the DEM minimises the sum of these.)
    double elastic_energy(double E_star, double r_ij, double a0, double approach);
  }  // namespace digby
}  // namespace pscreep
