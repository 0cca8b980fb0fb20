// Geometry of grains dissolved at a contact (docs/physics.md, section 3): each grain is a sphere
// truncated by a plane. The accumulated dissolved thickness Delta u reduces the unloaded
// centre distance h0 by Delta u; the flat radius a0 is the radius of the circle in which the
// two full spheres intersect at centre distance h0. Walls are flat and insoluble.
#pragma once

namespace pscreep
{
  namespace cap_geometry
  {
    /// Radius of the intersection circle of spheres r_i, r_j at centre distance h0
    /// (0 if they do not overlap; throws std::domain_error if one sphere contains the other's
    /// centre plane inconsistently, i.e. h0 <= |r_i - r_j|).
    double flat_radius_grain_grain(double r_i, double r_j, double h0);
    /// Inverse: the centre distance h0 at which spheres r_i, r_j intersect in a circle of
    /// radius a0 (a0 < min(r_i, r_j)).
    double centre_distance_grain_grain(double r_i, double r_j, double a0);
    /// Grain of radius r at centre-to-wall distance h0: a0^2 = r^2 - h0^2 (0 for h0 >= r).
    double flat_radius_grain_wall(double r, double h0);
    /// Inverse of flat_radius_grain_wall: h0 = sqrt(r^2 - a0^2).
    double centre_distance_grain_wall(double r, double a0);
    /// Volume removed from grain r by a cap of base radius a0 (the truncation), m^3.
    double cap_volume(double r, double a0);
  }  // namespace cap_geometry
}  // namespace pscreep
